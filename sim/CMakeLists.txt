# The simulator is one component target: it sees only sim/ and `common`.
starfish_add_component(starfish_sim sim
  emergency_beacon.cpp environment.cpp hull_model.cpp mission_evaluator.cpp scenario.cpp sensors.cpp side_scan.cpp sim_world.cpp simulator_component.cpp
  acoustic_modems.cpp mothership_clock.cpp target_scorer.cpp track_scorer.cpp
  vehicle_body.cpp
  LINKS Eigen3::Eigen PkgConfig::ODE starfish_acoustic starfish_ccl)

add_library(starfish_sim STATIC
  environment.cpp hull_model.cpp mission_evaluator.cpp scenario.cpp sensors.cpp sim_world.cpp simulator_component.cpp vehicle_body.cpp)
target_include_directories(starfish_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(starfish_sim PUBLIC starfish_common Eigen3::Eigen PkgConfig::ODE)

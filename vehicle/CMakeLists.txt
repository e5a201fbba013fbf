# One static library per component folder. Each links only starfish_common (and the message types
# through it) plus Eigen where it needs it, and sees only its own folder and `common`, so including
# another component's header fails to build (cmake/starfish_boundaries.cmake, tests/boundary/).
starfish_add_component(starfish_captain vehicle/captain
  captain/captain.cpp captain/captain_component.cpp captain/mission_mode.cpp)
starfish_add_component(starfish_chief_scientist vehicle/chief_scientist
  chief_scientist/chief_scientist.cpp chief_scientist/chief_scientist_component.cpp chief_scientist/payload_switch.cpp)
starfish_add_component(starfish_chart_checker vehicle/chart_checker
  chart_checker/chart_checker.cpp chart_checker/chart_checker_component.cpp chart_checker/chart_room.cpp
  chart_checker/collision_check.cpp
  LINKS Eigen3::Eigen)
starfish_add_component(starfish_health_monitor vehicle/health_monitor
  health_monitor/compass_cross_check.cpp health_monitor/depth_cross_check.cpp health_monitor/travel_agreement.cpp
  health_monitor/health_monitor.cpp health_monitor/health_monitor_component.cpp)
starfish_add_component(starfish_navigator vehicle/navigator
  navigator/depth_fallback.cpp navigator/navigator.cpp navigator/navigator_component.cpp
  LINKS Eigen3::Eigen)
starfish_add_component(starfish_obstacle_detector vehicle/obstacle_detector
  obstacle_detector/obstacle_detector.cpp obstacle_detector/obstacle_detector_component.cpp
  LINKS Eigen3::Eigen)
starfish_add_component(starfish_path_executor vehicle/path_executor
  path_executor/control.cpp path_executor/obstacle_avoidance.cpp path_executor/path_executor.cpp path_executor/path_executor_component.cpp
  path_executor/station_keeping.cpp path_executor/wheel_over.cpp path_executor/no_progress.cpp
  LINKS Eigen3::Eigen)
starfish_add_component(starfish_safety_officer vehicle/safety_officer
  safety_officer/safety_officer.cpp safety_officer/safety_officer_component.cpp)
starfish_add_component(starfish_signalling_officer vehicle/signalling_officer
  signalling_officer/command_window.cpp signalling_officer/frame_schedule.cpp signalling_officer/signalling_officer.cpp
  signalling_officer/signalling_officer_component.cpp signalling_officer/status_report.cpp
  LINKS starfish_ccl)
starfish_add_component(starfish_side_scan_scientist vehicle/side_scan_scientist
  side_scan_scientist/side_scan_scientist.cpp side_scan_scientist/side_scan_scientist_component.cpp
  side_scan_scientist/target_locator.cpp)
starfish_add_component(starfish_task_planner vehicle/task_planner
  task_planner/a_star.cpp task_planner/charted_obstacles.cpp task_planner/grid_search.cpp
  task_planner/particle_planner.cpp task_planner/path_modification.cpp task_planner/planning_grid.cpp task_planner/task_planner.cpp
  task_planner/task_planner_component.cpp task_planner/theta_star.cpp)

set(STARFISH_VEHICLE_COMPONENTS
  starfish_captain starfish_chart_checker starfish_chief_scientist starfish_health_monitor starfish_navigator
  starfish_obstacle_detector starfish_path_executor starfish_safety_officer starfish_signalling_officer
  starfish_side_scan_scientist starfish_task_planner PARENT_SCOPE)

# The registry of factories: the one place in vehicle/ that sees every component.
add_library(starfish_vehicle STATIC components.cpp)
target_link_libraries(starfish_vehicle PUBLIC starfish_source_root starfish_captain starfish_chart_checker
  starfish_chief_scientist starfish_health_monitor starfish_navigator starfish_obstacle_detector starfish_path_executor
  starfish_safety_officer starfish_signalling_officer starfish_side_scan_scientist starfish_task_planner starfish_common)

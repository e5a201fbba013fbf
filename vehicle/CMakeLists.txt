add_library(starfish_vehicle STATIC
  components.cpp
  captain/captain.cpp captain/captain_component.cpp captain/mission_mode.cpp
  health_monitor/health_monitor.cpp health_monitor/health_monitor_component.cpp
  navigator/navigator.cpp navigator/navigator_component.cpp
  path_executor/control.cpp path_executor/path_executor.cpp path_executor/path_executor_component.cpp
  task_planner/particle_planner.cpp task_planner/planning_grid.cpp task_planner/task_planner.cpp
  task_planner/task_planner_component.cpp task_planner/theta_star.cpp)
target_link_libraries(starfish_vehicle PUBLIC starfish_common Eigen3::Eigen)

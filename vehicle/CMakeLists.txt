add_library(starfish_vehicle STATIC
  components.cpp
  health_monitor/health_monitor.cpp health_monitor/health_monitor_component.cpp)
target_link_libraries(starfish_vehicle PUBLIC starfish_common)

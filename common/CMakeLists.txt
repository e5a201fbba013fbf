add_library(starfish_common STATIC
  bus.cpp channels.cpp chart.cpp chart_setting.cpp polygon.cpp rate_integral.cpp slot_clock.cpp operator_config.cpp geodesy.cpp clock.cpp component.cpp component_registry.cpp container.cpp diagnostics.cpp
  file_checksum.cpp message_set.cpp numbers.cpp parameters.cpp
  inbox.cpp lcm_bridge.cpp lcm_bus.cpp log_recorder.cpp log_set.cpp message.cpp mission_script.cpp request_reply.cpp scheduler.cpp
  state_machine.cpp threaded_runner.cpp vehicle_config.cpp xml_input.cpp actuator_arbiter.cpp)
# Consumers see `common/...` through a build-tree root that links only this folder, never the
# whole source tree (cmake/starfish_boundaries.cmake).
starfish_include_root(common common)
target_include_directories(starfish_common PUBLIC ${STARFISH_INCLUDE_ROOTS}/common)
target_link_libraries(starfish_common PUBLIC starfish_lcmtypes lcm::lcm tinyxml2::tinyxml2 spdlog::spdlog
  Threads::Threads ZLIB::ZLIB ${GeographicLib_LIBRARIES})
target_include_directories(starfish_common SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})

add_executable(starfish_tests
  test_main.cpp test_support.cpp test_state_machine.cpp test_bus.cpp test_container.cpp test_request_reply.cpp
  test_mission_script.cpp test_vehicle_config.cpp test_lcm.cpp test_health_monitor.cpp
  test_sim_dynamics.cpp test_sim_sensors.cpp test_chart.cpp test_scenarios.cpp test_navigation.cpp
  test_planners.cpp test_captain.cpp)
target_link_libraries(starfish_tests PRIVATE starfish_source_root starfish_headless starfish_vehicle starfish_sim starfish_common doctest::doctest
  nlohmann_json::nlohmann_json)
target_compile_definitions(starfish_tests PRIVATE
  STARFISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STARFISH_BINARY="$<TARGET_FILE:starfish>")
add_dependencies(starfish_tests starfish)
include(${PROJECT_SOURCE_DIR}/cmake/doctest_ctest.cmake)
starfish_add_doctests(starfish_tests)

add_subdirectory(boundary)

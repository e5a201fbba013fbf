add_executable(starfish_tests
  test_main.cpp test_support.cpp test_state_machine.cpp test_bus.cpp test_container.cpp test_request_reply.cpp
  test_mission_script.cpp test_vehicle_config.cpp test_lcm.cpp test_health_monitor.cpp
  test_sim_dynamics.cpp test_sim_inputs.cpp test_hull_model.cpp test_sim_sensors.cpp test_sonar_clutter.cpp test_chart.cpp
  test_chart_ray.cpp test_chart_input.cpp test_scenarios.cpp test_navigation.cpp test_obstacle_detector.cpp test_planners.cpp test_path_modification.cpp
  test_captain.cpp test_chart_checker.cpp test_obstacle_avoidance.cpp test_safety_officer.cpp test_shared_data.cpp test_mission_mode.cpp
  test_actuator_arbiter.cpp test_framework.cpp test_describe.cpp test_wiring.cpp test_launch.cpp
  test_message_set.cpp test_mission_evaluator.cpp test_chief_scientist.cpp test_side_scan.cpp test_emergency_beacon.cpp test_ccl_fields.cpp test_ccl_command.cpp test_ccl_text_and_path.cpp test_ccl_status.cpp test_ccl_reports.cpp test_ccl_state.cpp test_ccl_json.cpp
  test_ccl_published.cpp test_acoustic_physics.cpp test_acoustic_channel.cpp test_signalling_officer.cpp test_operator_link.cpp test_operator_config.cpp
  test_script_check.cpp test_command_records.cpp test_console_rules.cpp test_report.cpp
  test_lcm_bridge.cpp test_sim_outside_operator.cpp test_log_set.cpp test_network_recorder.cpp test_messages.cpp test_dvl_loss.cpp test_batch.cpp test_batch_runs.cpp)
target_link_libraries(starfish_tests PRIVATE starfish_source_root starfish_sim_arguments starfish_batch starfish_headless starfish_vehicle starfish_sim starfish_ccl starfish_acoustic starfish_operator
  starfish_console starfish_common doctest::doctest nlohmann_json::nlohmann_json)
# The LCM ports the tests use: 200 of this build's own (test::lcmUrl), from a hash of the build
# directory, so that two checkouts testing on one host at once do not share a port (multicast
# delivers to every socket on a port, whatever group it joined). STARFISH_TEST_PORT_BASE in the
# environment overrides it at run time.
string(MD5 build_hash "${CMAKE_BINARY_DIR}")
string(SUBSTRING "${build_hash}" 0 4 build_hash)
math(EXPR STARFISH_TEST_PORT_BASE "10000 + (0x${build_hash} % 250) * 200")
target_compile_definitions(starfish_tests PRIVATE
  STARFISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STARFISH_BINARY="$<TARGET_FILE:starfish>"
  STARFISH_TEST_PORT_BASE=${STARFISH_TEST_PORT_BASE})
add_dependencies(starfish_tests starfish)
include(${PROJECT_SOURCE_DIR}/cmake/doctest_ctest.cmake)
starfish_add_doctests(starfish_tests)

# The rules of the doctest main (tests/test_main.cpp), shown on the real test binary.
set(expect_run ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME doctest_unknown_suite_fails
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:starfish_tests>|--test-suite=no_such_suite" -DEXPECT_CODE=1
    "-DEXPECT_OUTPUT=no test case matches the filters" -P ${expect_run})
add_test(NAME doctest_unknown_test_case_fails
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:starfish_tests>|--test-suite=test_chart|--test-case=no such case"
    -DEXPECT_CODE=1 "-DEXPECT_OUTPUT=no test case matches the filters" -P ${expect_run})
# ../shared absent: skipped on a user's clone, a failure under CI=true.
add_test(NAME shared_data_absent_is_skipped
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${CMAKE_COMMAND}|-E|env|--unset=CI|STARFISH_SHARED_DIR=${CMAKE_CURRENT_BINARY_DIR}/no-shared|$<TARGET_FILE:starfish_tests>|--test-suite=test_shared_data"
    -DEXPECT_CODE=77 "-DEXPECT_OUTPUT=SKIPPED: .*no-shared/data/charts/portsmouth_sh2007_1m.grid is not present" -P ${expect_run})
add_test(NAME shared_data_absent_fails_in_ci
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${CMAKE_COMMAND}|-E|env|CI=true|STARFISH_SHARED_DIR=${CMAKE_CURRENT_BINARY_DIR}/no-shared|$<TARGET_FILE:starfish_tests>|--test-suite=test_shared_data"
    -DEXPECT_CODE=1 "-DEXPECT_OUTPUT=CI=true but .*portsmouth_sh2007_1m.grid is absent" -P ${expect_run})

# The multi-process mission commanded only through the acoustic link: launch + modem, started and
# then aborted to the start from `starfish operator` (the build's ports, offsets 120 and 121).
math(EXPR fly_vehicle_port "${STARFISH_TEST_PORT_BASE} + 120")
math(EXPR fly_mothership_port "${STARFISH_TEST_PORT_BASE} + 121")
add_test(NAME multiprocess_operator_start_abort
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/fly-over-modem.sh --starfish $<TARGET_FILE:starfish> --warp 20 --abort-after 5
    --vehicle-url "udpm://239.255.76.67:${fly_vehicle_port}?ttl=0" --mothership-url "udpm://239.255.76.67:${fly_mothership_port}?ttl=0"
    --logs ${CMAKE_CURRENT_BINARY_DIR}/fly-over-modem --timeout 120)
# Its command window in the build tree, not the user's state folder; each run's recordings (some
# megabytes) replace the last run's.
set_tests_properties(multiprocess_operator_start_abort PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
  ENVIRONMENT STARFISH_STATE_DIR=${CMAKE_CURRENT_BINARY_DIR}/fly-over-modem/state FIXTURES_REQUIRED fly_over_modem_clean)
add_test(NAME multiprocess_operator_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/fly-over-modem)
set_tests_properties(multiprocess_operator_clean PROPERTIES FIXTURES_SETUP fly_over_modem_clean)

add_subdirectory(boundary)
add_subdirectory(install)

# The console under the offscreen platform, with QTest (docs/console.md): the build's ports at
# offsets 141 (a fake vehicle), 142 (a warp-mode sim's mothership network) and 143 (its log replayed).
find_package(Qt5 REQUIRED COMPONENTS Test)
add_executable(console_tests console/test_console.cpp)
set_target_properties(console_tests PROPERTIES AUTOMOC ON)
target_link_libraries(console_tests PRIVATE starfish_source_root starfish_console Qt5::Test)
target_compile_definitions(console_tests PRIVATE STARFISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STARFISH_BINARY="$<TARGET_FILE:starfish>"
  STARFISH_TEST_PORT_BASE=${STARFISH_TEST_PORT_BASE})
add_dependencies(console_tests starfish)
add_test(NAME console_tests COMMAND console_tests)
set_tests_properties(console_tests PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

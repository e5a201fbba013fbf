add_subdirectory(headless)

# `starfish report`'s figures, drawn with the console's code (docs/console.md).
add_library(starfish_report STATIC report/report_figures.cpp)
target_link_libraries(starfish_report PUBLIC starfish_source_root starfish_console)

# `starfish sim`'s argument parser alone, for the command and its fuzz target (sim_arguments.hpp).
add_library(starfish_sim_arguments STATIC starfish/sim_arguments.cpp starfish/link_options.cpp starfish/data_dir.cpp)
target_link_libraries(starfish_sim_arguments PUBLIC starfish_source_root starfish_headless CLI11::CLI11)

# `starfish batch`'s spec, cases, statistics and figures (docs/batch.md); its process pool is in
# the command.
add_library(starfish_batch STATIC batch/distribution.cpp batch/batch_spec.cpp batch/batch_case.cpp batch/obstacle_field.cpp
  batch/case_outcome.cpp batch/batch_statistics.cpp batch/batch_directory.cpp batch/batch_report.cpp batch/batch_figures.cpp)
target_link_libraries(starfish_batch PUBLIC starfish_source_root starfish_sim starfish_console nlohmann_json::nlohmann_json)

# The commit the build was made from, for a batch's manifest: rewritten at each build when it changed.
set(build_commit_header ${PROJECT_BINARY_DIR}/generated/build_commit.hpp)
add_custom_target(starfish_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_commit_header} -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${build_commit_header} VERBATIM)

add_executable(starfish
  starfish/main.cpp starfish/mission_command.cpp starfish/runner_commands.cpp
  starfish/signals.cpp starfish/sim_command.cpp starfish/describe_command.cpp
  starfish/log_command.cpp starfish/ccl_command.cpp starfish/modem_command.cpp
  starfish/operator_command.cpp starfish/summary_json.cpp starfish/report_command.cpp starfish/child_process.cpp
  starfish/network_recorder.cpp starfish/batch_command.cpp starfish/batch_pool.cpp)
add_dependencies(starfish starfish_build_commit)
target_include_directories(starfish PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(starfish PRIVATE starfish_source_root starfish_sim_arguments starfish_report starfish_batch starfish_headless starfish_vehicle starfish_sim starfish_common starfish_ccl starfish_operator
  CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(starfish PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# No source path is compiled in: `starfish` finds its data at run time (tools/starfish/data_dir.hpp).
# In the build tree this file, next to the binary and never installed, names the source tree.
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/starfish-data-dir CONTENT "${PROJECT_SOURCE_DIR}\n")
install(TARGETS starfish RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The operator's console (docs/console.md); finds its data as `starfish` does.
add_executable(starfish-console console/main.cpp starfish/data_dir.cpp)
target_link_libraries(starfish-console PRIVATE starfish_source_root starfish_console CLI11::CLI11)
set_target_properties(starfish-console PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS starfish-console RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

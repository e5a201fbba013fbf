add_subdirectory(headless)

add_executable(starfish
  starfish/main.cpp starfish/mission_command.cpp starfish/runner_commands.cpp starfish/signals.cpp
  starfish/sim_command.cpp)
target_link_libraries(starfish PRIVATE starfish_source_root starfish_headless starfish_vehicle starfish_sim starfish_common CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(starfish PRIVATE STARFISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(starfish PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE starfish_sim starfish_vehicle starfish_common)
target_compile_definitions(sim_bench PRIVATE STARFISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `cmake --build build --target bench` prints every benchmark's figures.
add_custom_target(bench
  COMMAND sim_bench
  DEPENDS sim_bench
  USES_TERMINAL)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE starfish_source_root starfish_sim starfish_vehicle starfish_common)

add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE starfish_source_root starfish_vehicle starfish_common)

add_executable(stack_bench stack_bench.cpp)
target_link_libraries(stack_bench PRIVATE starfish_source_root starfish_headless)

foreach(bench sim_bench planner_bench stack_bench)
  target_compile_definitions(${bench} PRIVATE STARFISH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# `cmake --build build --target bench` prints every benchmark's figures.
add_custom_target(bench
  COMMAND sim_bench
  COMMAND stack_bench
  COMMAND planner_bench
  DEPENDS sim_bench stack_bench planner_bench
  USES_TERMINAL)

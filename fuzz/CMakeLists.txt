# libFuzzer targets, built only in the sanitizer build (STARFISH_SANITIZE, scripts/sanitize.sh):
# each links libFuzzer's main; fuzz/run-fuzz.sh seeds and runs one (docs/robustness.md, "Fuzzing").
set(STARFISH_FUZZ_TARGETS "")
function(starfish_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE starfish_source_root ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(STARFISH_FUZZ_TARGETS ${STARFISH_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

starfish_fuzz_target(ccl_decode_fuzz starfish_ccl)
starfish_fuzz_target(mission_script_fuzz starfish_common)
starfish_fuzz_target(vehicle_config_fuzz starfish_vehicle starfish_common)
starfish_fuzz_target(chart_fuzz starfish_common)
starfish_fuzz_target(sim_arguments_fuzz starfish_sim_arguments)
add_custom_target(fuzz_targets DEPENDS ${STARFISH_FUZZ_TARGETS})

#!/usr/bin/env bash
# The sanitizer stage of the tests (docs/robustness.md): builds build-sanitize/ with clang, ASan,
# UBSan and float-cast-overflow (every finding fatal), runs the unit test suites there, and runs
# each libFuzzer target for STARFISH_FUZZ_SECONDS (default 30). scripts/test.sh runs it last.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${STARFISH_FUZZ_SECONDS:-30}
# -O1: the sanitizers' usual level, a third of -O2's build time here; asserts stay on.
CC=clang CXX=clang++ cmake -S . -B build-sanitize -DSTARFISH_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" ${STARFISH_SANITIZE_CMAKE_ARGS:-} >/dev/null
cmake --build build-sanitize -j "$(nproc)" --target starfish_tests starfish fuzz_targets
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The doctest suites, but for those that fly whole missions (their code runs in the unit suites too,
# and under the sanitizers a mission takes minutes).
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" --timeout 900 -R '^test_' \
  -E '^test_(scenarios|dvl_loss|report|sim_outside_operator|shared_data|batch_runs)$'
for target in ccl_decode_fuzz mission_script_fuzz vehicle_config_fuzz chart_fuzz sim_arguments_fuzz; do
  log=build-sanitize/fuzz/$target.log
  if ! bash fuzz/run-fuzz.sh build-sanitize "$target" "$seconds" >"$log" 2>&1; then
    cat "$log"
    echo "sanitize: $target failed; the input is build-sanitize/fuzz/$target-crash-* (or -timeout-, -oom-)" >&2
    exit 1
  fi
  echo "sanitize: $target, $seconds s: $(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$') executions, no failure"
done

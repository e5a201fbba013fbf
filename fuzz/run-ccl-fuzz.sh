#!/usr/bin/env bash
# Builds the CCL decoder's libFuzzer target with clang, ASan and UBSan, seeds it with a valid frame
# of every message type, and runs it for SECONDS (default 60) or RUNS executions:
#   fuzz/run-ccl-fuzz.sh OUT_DIR [SECONDS] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1 seconds=${2:-60} runs=${3:-}
mkdir -p "$out/corpus"
clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I. \
  ccl/command.cpp ccl/fields.cpp ccl/frame.cpp ccl/json.cpp ccl/reports.cpp ccl/state.cpp ccl/status.cpp \
  ccl/text_and_path.cpp fuzz/ccl_decode_fuzz.cpp -o "$out/ccl_decode_fuzz"
# The seed corpus: one frame of each type, as raw bytes.
for hex in $(grep -v '^#' fuzz/ccl-seeds.txt); do
  printf '%s' "$hex" | xxd -r -p >"$out/corpus/$hex"
done
limit=(-max_total_time="$seconds")
[ -n "$runs" ] && limit=(-runs="$runs")
exec "$out/ccl_decode_fuzz" "${limit[@]}" -max_len=64 -print_final_stats=1 -artifact_prefix="$out/" "$out/corpus"

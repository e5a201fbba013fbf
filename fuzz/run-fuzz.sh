#!/usr/bin/env bash
# Seeds one libFuzzer target of the sanitizer build with the shipped files and runs it for SECONDS
# (default 60) or, given RUNS, for that many executions (docs/robustness.md, "Fuzzing"):
#   fuzz/run-fuzz.sh BUILD_DIR TARGET [SECONDS] [RUNS]
# The corpus grows in BUILD_DIR/fuzz/TARGET-corpus; a crash is written as BUILD_DIR/fuzz/TARGET-crash-* and fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1 target=$2 seconds=${3:-60} runs=${4:-}
binary="$build/fuzz/$target"
[ -x "$binary" ] || { echo "run-fuzz: $binary is not built (scripts/sanitize.sh builds it)" >&2; exit 2; }
corpus="$build/fuzz/$target-corpus"
mkdir -p "$corpus"
seed() { cp "$@" "$corpus/"; }
case $target in
  ccl_decode_fuzz)
    for hex in $(grep -v '^#' fuzz/ccl-seeds.txt); do printf '%s' "$hex" | xxd -r -p >"$corpus/$hex"; done
    max_len=64 ;;
  mission_script_fuzz) seed missions/*.xml missions/scenarios/*.xml; max_len=8192 ;;
  vehicle_config_fuzz) seed vehicle/config/*.xml; max_len=8192 ;;
  chart_fuzz)
    # Each shipped chart cut to its header and a corner of 6 x 6 cells: the parser sees every
    # header form, and an execution stays short.
    for grid in missions/charts/*.grid; do
      awk '/^#/ { if ($0 ~ /rows/) { sub(/rows [0-9]+/, "rows 6"); sub(/cols [0-9]+/, "cols 6") } print; next }
           rows < 6 { line = $1; for (i = 2; i <= 6; i++) line = line " " $i; print line; rows++ }' \
        "$grid" >"$corpus/$(basename "$grid")"
    done
    max_len=4096 ;;
  sim_arguments_fuzz)
    # Each scenario's command line, its words NUL-separated as the target splits them.
    for args in tests/scenarios/*.args; do
      tr -s ' \n' '\0\0' <"$args" >"$corpus/$(basename "$args")"
    done
    max_len=1024 ;;
  *) echo "run-fuzz: unknown target '$target'" >&2; exit 2 ;;
esac
limit=(-max_total_time="$seconds")
[ -n "$runs" ] && limit=(-runs="$runs")
exec "$binary" "${limit[@]}" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$build/fuzz/$target-" "$corpus"

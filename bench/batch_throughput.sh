#!/usr/bin/env bash
# `starfish batch run`'s throughput, and its speed-up from 1 worker to 2: the same CASES cases of a
# spec at --jobs 1 and at --jobs 2, alternated pair by pair in one run so the machine's load falls
# on both alike. Prints each pair, then cases per minute at each and the ratio, as median [range].
# Usage: bench/batch_throughput.sh [PAIRS] [CASES] [SPEC] [STARFISH]
#   (default 5 pairs of 10 cases of missions/batch/control-envelope.xml, build/starfish)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
pairs=${1:-5}
cases=${2:-10}
spec=${3:-$here/missions/batch/control-envelope.xml}
starfish=${4:-$here/build/starfish}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Wall seconds of one batch of `cases` at $1 workers, in a directory of its own.
seconds() {
  local dir="$work/j$1-$RANDOM$RANDOM" start end
  start=$(date +%s.%N)
  "$starfish" batch run "$spec" --out "$dir" --runs "$cases" --jobs "$1" >/dev/null
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }'
}
one=() two=() speedup=()
for pair in $(seq "$pairs"); do
  t1=$(seconds 1)
  t2=$(seconds 2)
  one+=("$(awk -v t="$t1" -v n="$cases" 'BEGIN { print 60 * n / t }')")
  two+=("$(awk -v t="$t2" -v n="$cases" 'BEGIN { print 60 * n / t }')")
  speedup+=("$(awk -v a="$t1" -v b="$t2" 'BEGIN { print a / b }')")
  echo "pair $pair: $cases cases, --jobs 1 ${t1} s, --jobs 2 ${t2} s"
done
summary() {
  printf '%s\n' "${@:2}" | sort -g | awk -v what="$1" '{ v[NR] = $1 } END {
    printf "%s: median %.2f [%.2f-%.2f] over %d pairs\n", what, v[int((NR + 1) / 2)], v[1], v[NR], NR }'
}
echo "spec $(basename "$spec"), $(nproc) cores, load before the last pair: $(cut -d' ' -f1-3 /proc/loadavg)"
summary "cases per minute at --jobs 1" "${one[@]}"
summary "cases per minute at --jobs 2" "${two[@]}"
summary "speed-up from 1 worker to 2" "${speedup[@]}"

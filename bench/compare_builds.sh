#!/usr/bin/env bash
# Compares two builds of `starfish` on the default mission in one run, alternating them so that
# machine noise hits both alike: median and range of the wall time of each, and their ratio.
#   bench/compare_builds.sh OLD_STARFISH NEW_STARFISH [RUNS]     (RUNS defaults to 5)
set -euo pipefail
cd "$(dirname "$0")/.."
old=$1 new=$2 runs=${3:-5}
args="missions/default.xml --chart missions/charts/terrain-15m.grid --current 0.5@45 --json"
declare -a old_times new_times
wall() {  # prints the wall time of one run, in seconds; pinned to one core like stack_bench
  taskset -c 0 "$1" sim $args 2>/dev/null | python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["wall_time_s"], j["outcome"])'
}
for ((i = 0; i < runs; i++)); do
  read -r t o <<<"$(wall "$old")"; old_times+=("$t"); old_outcome=$o
  read -r t o <<<"$(wall "$new")"; new_times+=("$t"); new_outcome=$o
done
python3 - "$old_outcome" "$new_outcome" "${old_times[*]}" "${new_times[*]}" <<'PY'
import statistics, sys
old_outcome, new_outcome = sys.argv[1], sys.argv[2]
old = [float(x) for x in sys.argv[3].split()]
new = [float(x) for x in sys.argv[4].split()]
for name, times, outcome in (("old", old, old_outcome), ("new", new, new_outcome)):
    print(f"{name}: {outcome}, wall median {statistics.median(times):.3f} s (min {min(times):.3f}, max {max(times):.3f}) over {len(times)} runs")
print(f"new / old wall time: {statistics.median(new) / statistics.median(old):.3f}")
PY

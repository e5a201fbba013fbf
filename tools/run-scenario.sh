#!/usr/bin/env bash
# Runs one regression scenario by hand: tools/run-scenario.sh NAME [extra starfish sim options]
# (NAME is a file in tests/scenarios/ without .args; `ls tests/scenarios` lists them).
# Prints the run's summary, then the scenario's verdict: exit 0 when the run ended with the
# outcome tests/scenarios/expected-outcomes gives it (an ABORTED scenario passes by aborting),
# 1 when it did not, 2 for bad input. The numbers each scenario asserts are test_scenarios'.
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?usage: tools/run-scenario.sh NAME [options]  (names: $(ls tests/scenarios | grep '\.args$' | sed 's/\.args$//' | tr '\n' ' '))}
shift
args_file="tests/scenarios/$name.args"
[ -f "$args_file" ] || { echo "run-scenario: no scenario '$name' (no $args_file)" >&2; exit 2; }
expected=$(awk -v name="$name" '$1 == name { print $2 }' tests/scenarios/expected-outcomes)
[ -n "$expected" ] || { echo "run-scenario: no expected outcome for '$name' in tests/scenarios/expected-outcomes" >&2; exit 2; }
# An .args file holds shell words: a ';' inside a --command is quoted there.
extra=("$@")
eval "set -- $(cat "$args_file")"
summary=$(mktemp)
trap 'rm -f "$summary"' EXIT
status=0
build/starfish sim "$@" "${extra[@]}" | tee "$summary" || status=$?
# 0 and 1 are a run that ended (completed, or any other outcome); anything else is no run.
[ "$status" -le 1 ] || exit "$status"
# The outcome from the human summary ("outcome: X") or the JSON ("outcome": "X").
outcome=$(sed -n -E 's/^outcome: ([A-Z]+).*/\1/p; s/^ *"outcome": "([A-Z]+)".*/\1/p' "$summary" | head -n 1)
if [[ "|$expected|" == *"|$outcome|"* ]]; then
  echo "run-scenario: $name passed: outcome $outcome, as expected" >&2
  exit 0
fi
echo "run-scenario: $name FAILED: outcome ${outcome:-none}, expected $expected" >&2
exit 1

#!/usr/bin/env bash
# Runs one regression scenario by hand: tools/run-scenario.sh NAME [extra starfish sim options]
# (NAME is a file in tests/scenarios/ without .args; `ls tests/scenarios` lists them).
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?usage: tools/run-scenario.sh NAME [options]  (names: $(ls tests/scenarios | sed 's/\.args$//' | tr '\n' ' '))}
shift
args_file="tests/scenarios/$name.args"
[ -f "$args_file" ] || { echo "run-scenario: no scenario '$name' (no $args_file)" >&2; exit 2; }
# An .args file holds shell words: a ';' inside a --command is quoted there.
extra=("$@")
eval "set -- $(cat "$args_file")"
exec build/starfish sim "$@" "${extra[@]}"

#!/usr/bin/env bash
# One command: install dependencies, build, run the default simulated mission and print its summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
exec build/starfish mission check missions/default.xml "$@"

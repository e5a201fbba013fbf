#!/usr/bin/env bash
# One command: install dependencies, build, run the default simulated mission and print its summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
exec build/starfish sim missions/default.xml --mission 1 --chart missions/charts/terrain-15m.grid --current 0.5@45 \
  --log logs/default-mission.lcm "$@"

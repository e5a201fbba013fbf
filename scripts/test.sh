#!/usr/bin/env bash
# One command: install dependencies, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
# The sanitizer stage (docs/robustness.md); STARFISH_SANITIZE_STAGE=0 leaves it out of a local run.
[ "${STARFISH_SANITIZE_STAGE:-1}" = 0 ] || bash scripts/sanitize.sh

#!/usr/bin/env bash
# Rewrites missions/batch/ci-baseline.txt from a fresh run of CI's batch (tests/test_batch_runs.cpp):
# each case's id and class. Run it when a change makes a case pass that failed, and commit the
# baseline with the change.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
build/starfish batch run missions/batch/ci.xml --out "$out/ci" --jobs "$(nproc)" >/dev/null
{
  echo "# CI's batch (missions/batch/ci.xml): case and class, written by tools/update-batch-baseline.sh"
  for f in "$out"/ci/cases/c*.json; do
    echo "$(grep -o '"id":"c[0-9]*"' "$f" | head -1 | cut -d'"' -f4) $(grep -o '"class":"[A-Z_]*"' "$f" | head -1 | cut -d'"' -f4)"
  done
} > missions/batch/ci-baseline.txt
echo "update-batch-baseline: $(grep -c SUCCESS missions/batch/ci-baseline.txt) of $(grep -vc '^#' missions/batch/ci-baseline.txt) cases succeed"

#!/usr/bin/env bash
# Regenerates the reference docs from the components' declarations (checked by tests/test_describe.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
build/starfish describe --markdown > docs/components.md
build/starfish describe --channels --markdown > docs/channels.md
echo "update-docs: docs/components.md and docs/channels.md regenerated"

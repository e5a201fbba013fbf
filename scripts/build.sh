#!/usr/bin/env bash
# Configures and builds into build/ (Release). STARFISH_WERROR=ON makes warnings fatal (CI sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
werror=${STARFISH_WERROR:-OFF}
[ "${CI:-}" = "true" ] && werror=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSTARFISH_WERROR="$werror" >/dev/null
cmake --build build -j "$(nproc)"

#!/usr/bin/env bash
# Installs every build and run dependency from Debian 12's archive. Idempotent, non-interactive.
set -euo pipefail
packages=(
  build-essential cmake
  liblcm-dev liblcm-bin libeigen3-dev libode-dev libtinyxml2-dev qtbase5-dev doctest-dev
  libcli11-dev nlohmann-json3-dev libgeographiclib-dev libspdlog-dev zlib1g-dev libqt5charts5-dev fonts-dejavu-core
  clang libclang-rt-14-dev xxd parallel
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

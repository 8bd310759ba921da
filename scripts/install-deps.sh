#!/usr/bin/env bash
# Installs every Debian 12 package gaitdds needs to build, test and benchmark.
# Idempotent: when all packages are already installed it changes nothing and
# skips `apt-get update` (set GAITDDS_FORCE_APT_UPDATE=1 to refresh anyway).
set -euo pipefail

packages=(
  build-essential cmake ninja-build git
  clang-format
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-scipy
)

missing=()
for pkg in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -eq 0 ] && [ "${GAITDDS_FORCE_APT_UPDATE:-0}" != 1 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

echo "install-deps: installing ${missing[*]:-(refresh)}"
"${sudo_cmd[@]}" apt-get update
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${packages[@]}"

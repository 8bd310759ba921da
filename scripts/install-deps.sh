#!/usr/bin/env bash
# Installs every Debian 12 package gaitdds needs to build, test and benchmark,
# and the npm packages of the Foxglove decoder test (tests/mcap_decode).
# Idempotent: when all packages are already installed it changes nothing and
# skips `apt-get update` (set GAITDDS_FORCE_APT_UPDATE=1 to refresh anyway).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build git iproute2
  clang-format clang libclang-rt-14-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libcli11-dev
  openssl libssl-dev tcpdump
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-scipy
)

missing=()
for pkg in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

if [ ${#missing[@]} -eq 0 ] && [ "${GAITDDS_FORCE_APT_UPDATE:-0}" != 1 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
else
  echo "install-deps: installing ${missing[*]:-(refresh)}"
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${packages[@]}"
fi

# Node.js and npm: Debian's, unless the machine already has them (e.g. from
# NodeSource, whose nodejs package conflicts with Debian's npm).
if ! command -v npm > /dev/null; then
  echo "install-deps: installing nodejs npm"
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends nodejs npm ||
    echo "install-deps: npm unavailable; the Foxglove decoder test will skip"
fi
# The official MCAP reader and Foxglove's OMG IDL / CDR decoders, at the
# versions in tests/mcap_decode/package-lock.json.
if command -v npm > /dev/null; then
  lock=tests/mcap_decode/package-lock.json
  installed=tests/mcap_decode/node_modules/.package-lock.json
  if [ -f "$installed" ] && [ "$installed" -nt "$lock" ]; then
    echo "install-deps: npm packages of tests/mcap_decode already installed"
  else
    echo "install-deps: npm ci in tests/mcap_decode"
    (cd tests/mcap_decode && npm ci --no-audit --no-fund)
  fi
fi

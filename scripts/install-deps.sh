#!/usr/bin/env bash
# Installs every Debian 12 package gaitdds needs to build, test and benchmark,
# the npm packages of the live view's page (built into
# services/live_view/web/dist) and those of the tests that use Foxglove's
# decoders and a headless browser (tests/mcap_decode, tests/live_view).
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
  libwebsocketpp-dev libasio-dev nlohmann-json3-dev chromium
  openssl libssl-dev tcpdump nftables faketime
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
# Each npm folder at the versions of its package-lock.json: the official
# MCAP reader and Foxglove's decoders (tests/mcap_decode), the page's
# libraries and bundler (services/live_view/web, then bundled into dist/),
# Foxglove's WebSocket client and puppeteer-core (tests/live_view).
npm_ci() {  # FOLDER
  local installed=$1/node_modules/.package-lock.json
  if [ -f "$installed" ] && [ "$installed" -nt "$1/package-lock.json" ]; then
    echo "install-deps: npm packages of $1 already installed"
  else
    echo "install-deps: npm ci in $1"
    (cd "$1" && npm ci --no-audit --no-fund)
  fi
}
if command -v npm > /dev/null; then
  npm_ci tests/mcap_decode
  npm_ci tests/live_view
  npm_ci services/live_view/web
  (cd services/live_view/web && npm run --silent build > /dev/null) && echo "install-deps: live view page built"
fi

#!/usr/bin/env bash
# The README's first command: installs every Debian package gaitdds needs,
# builds it (Release, warnings as errors) and runs the main job, gait-demo.
# Arguments are passed on to gait-demo (see: build/release/tools/gait-demo/gait-demo --help).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/release
exec build/release/tools/gait-demo/gait-demo "$@"

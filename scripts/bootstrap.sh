#!/usr/bin/env bash
# The README's first command: installs every Debian package gaitdds needs,
# builds it (Release, warnings as errors) and runs the main job: a simulated
# walk through the whole DDS pipeline (deploy/run-demo.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/release
exec deploy/run-demo.sh build/release

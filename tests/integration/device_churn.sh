#!/usr/bin/env bash
# Devices that come and go: 30 devices, 4 at a time, 8 s each, through an
# estimator and a classifier whose DDS writers and readers hold 12 devices
# (the shipped profiles hold 512: bench/churn/run.sh goes past that with
# 1000). Asserted by bench/churn/run.sh --check: every device answered valid
# (phase and mode), released by both services after 5 s idle, no answer
# that could not be written, and the resident memory at the end within 10 %
# of that with the first 4 devices. Without releasing (idle_release_s: 0)
# the thirteenth device and after get no answers.
set -euo pipefail
BUILD_DIR=$1
OUT=$2
SOURCE_DIR=$(cd "$(dirname "$0")/../.." && pwd)
"$SOURCE_DIR/bench/churn/run.sh" --build-dir "$BUILD_DIR" --devices 30 --concurrent 4 --device-s 8 \
  --idle-release-s 5 --max-instances 12 --work "$OUT" --check

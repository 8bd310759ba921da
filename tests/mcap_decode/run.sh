#!/usr/bin/env bash
# Runs decode.mjs on the recording integration.replay_record left behind.
# Skips (77) only when Node.js/npm are not available; missing npm packages
# are a failure (scripts/install-deps.sh installs them).
# Usage: run.sh REPLAY_RECORD_WORK_DIR
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/skip.sh"
here=$(cd "$(dirname "$0")" && pwd)
work=$1
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  skip_without_tool "Node.js/npm not available, so the Foxglove decoders cannot run"
fi
if [ ! -d "$here/node_modules/@mcap/core" ] || [ ! -d "$here/node_modules/@foxglove/omgidl-serialization" ]; then
  echo "FAIL: npm packages missing in $here (run scripts/install-deps.sh)"
  exit 1
fi
recording=$(ls "$work"/recordings/*.mcap | head -1)
cut=$(ls "$work"/killed/*.mcap | head -1)
node "$here/decode.mjs" "$recording" "$work/walk.csv" "$work/decoded.csv" --cut "$cut"

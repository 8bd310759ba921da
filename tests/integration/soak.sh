#!/usr/bin/env bash
# bench/soak/run.sh for 2 minutes with a fault every 12 s: each of its eight
# faults once (kill -9 of each service, a 2 s link cut, an MCU reset, corrupted
# frames, a full disk) on the two-host deployment, and all of its checks on
# the samples: outside the fault windows every one answered, 99 % valid, none
# missing from the recordings; no valid answer older than 30 ms anywhere;
# every file readable. No process lives 3 minutes, so memory growth is left to
# the long run (docs/reliability.md). Needs root (ip netns, a tmpfs): skips
# (77) without it.
set -euo pipefail
exec "$(dirname "$0")/../../bench/soak/run.sh" --minutes 2 --fault-every-s 12 --build-dir "$1" --work "$2"

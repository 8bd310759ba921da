#!/usr/bin/env bash
# End to end, separate processes: gait-mcu-sim streams a simulated walk with
# transitions over a pseudo-terminal → sensor_bridge → estimator + classifier
# → downlink frames back to gait-mcu-sim. Every sample must get exactly one
# answer, and every valid answer must equal the offline batch pipeline on
# the same samples.
source "$(dirname "$0")/lib.sh" "$1" "$2" 41

make_walk NW:2,LW:6,SA:6,LW:4,SD:6,LW:4
start_services
"$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 --print-every-s 5 \
  --uplink-log "$WORK/uplink.csv" --downlink-log "$WORK/downlink.csv" > "$WORK/mcu-sim.log" 2>&1 ||
  fail "gait-mcu-sim failed"
cat "$WORK/mcu-sim.log"
stop bridge
stop estimator
stop classifier

check_against_batch "$WORK/sensor_bridge.yaml" 540  # 2 s standing, the start of walking
echo "PASSED"

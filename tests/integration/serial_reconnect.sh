#!/usr/bin/env bash
# The MCU's serial device disappears and comes back (cable pulled, MCU reset):
# the bridge must reopen it, and the services must take the MCU's restarted
# sequence numbers as a new count and answer again, without a restart.
source "$(dirname "$0")/lib.sh" "$1" "$2" 44

make_walk NW:2,LW:5
start_services
"$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.2 --print-every-s 0 \
  --downlink-log "$WORK/downlink-1.csv" > "$WORK/mcu-sim-1.log" 2>&1 || fail "first gait-mcu-sim failed"
wait_for_log bridge "link down" 3
"$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.0 --linger-s 0.2 --print-every-s 0 \
  --downlink-log "$WORK/downlink-2.csv" > "$WORK/mcu-sim-2.log" 2>&1 || fail "second gait-mcu-sim failed"
stop bridge
stop estimator
stop classifier

ups=$(grep -c "link up" "$WORK/bridge.log" || true)
[[ $ups -ge 2 ]] || fail "the bridge did not reopen the device (link up $ups times)"
grep -q "sequence restarted" "$WORK/bridge.log" || fail "the restarted sequence numbers were not noticed"
for session in 1 2; do
  valid=$(awk -F, 'NR > 1 && $3 == 1 { n++ } END { print n + 0 }' "$WORK/downlink-$session.csv")
  echo "session $session: $valid valid answers"
  [[ $valid -gt 800 ]] || fail "session $session: only $valid valid answers"
done
echo "PASSED"

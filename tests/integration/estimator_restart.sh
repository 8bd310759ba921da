#!/usr/bin/env bash
# Kills the estimator (SIGKILL) mid-stream: the bridge's downlink must turn
# invalid within two deadline periods (2 × 10 ms) of the last valid answer,
# and valid again as soon as the estimator is restarted (3 s later): it
# rebuilds its pseudo-integrators from the bridge's recent samples
# (gait/imu_history) instead of settling for 3 s of live walking.
source "$(dirname "$0")/lib.sh" "$1" "$2" 42

make_walk NW:2,LW:14
start_services
start mcu_sim "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 \
  --print-every-s 1 --downlink-log "$WORK/downlink.csv"
sleep 6
kill -KILL "$PID_estimator"
wait "$PID_estimator" 2>/dev/null || true
sleep 3
start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
wait "$PID_mcu_sim" || fail "gait-mcu-sim failed"
cat "$WORK/mcu_sim.log"
wait_for_log bridge "lost the gait/phase publisher" 1
stop bridge
stop estimator
stop classifier

read -r last_valid first_invalid next_valid <<< "$(downlink_outage "$WORK/downlink.csv")"
detection_ms=$(awk -v a="$last_valid" -v b="$first_invalid" 'BEGIN { printf "%.1f", b - a }')
awk -v d="$detection_ms" 'BEGIN { exit !(d > 0 && d <= 20.0) }' ||
  fail "downlink did not turn invalid within 20 ms of the last valid answer (${detection_ms} ms)"
awk -v r="$next_valid" 'BEGIN { exit !(r > 0) }' || fail "no valid answer after the estimator was restarted"
outage_ms=$(awk -v a="$last_valid" -v b="$next_valid" 'BEGIN { printf "%.0f", b - a }')
echo "estimator killed: last valid answer → first invalid frame ${detection_ms} ms (limit 20 ms); valid again after ${outage_ms} ms"
awk -v o="$outage_ms" 'BEGIN { exit !(o > 3000 && o < 5000) }' ||
  fail "the outage lasted ${outage_ms} ms, expected the 3 s before the restart and at most 2 s more"
grep -q "filters rebuilt from .* settled" "$WORK/estimator.log" || fail "the restarted estimator did not warm-start"
after=$(awk -F, -v t="$next_valid" 'NR > 1 && $1 / 1e6 >= t && $3 == 1 { n++ } END { print n + 0 }' "$WORK/downlink.csv")
[[ $after -gt 200 ]] || fail "only $after valid answers after the restart"
echo "PASSED"

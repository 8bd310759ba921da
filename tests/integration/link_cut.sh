#!/usr/bin/env bash
# The two-host deployment with the link between the hosts cut for 2 s: the
# bridge (its own network namespace, with gait-mcu-sim) must send "invalid"
# within 100 ms of the last valid estimate and valid estimates again within
# 1 s of the link returning: the estimator and the classifier rebuild their
# pseudo-integrators from the bridge's recent samples, which cover the cut
# (docs/reliability.md); the recorder (in the companion's namespace) must
# leave a gap in its file, not a corrupt file. Needs root (ip netns): skips
# (77) without it.
source "$(dirname "$0")/lib.sh" "$1" "$2" 51
use_two_hosts cut

make_walk NW:2,LW:18
start companion ip netns exec "$NS_COMPANION" "$LAUNCH" companion --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/companion-logs" --calibration-file "$WORK/calibration.yaml"
start bridge ip netns exec "$NS_BRIDGE" "$LAUNCH" bridge --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/bridge-logs" --serial-device "$WORK/mcu"
start mcu_sim ip netns exec "$NS_BRIDGE" "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" \
  --start-delay-s 3 --linger-s 0.5 --print-every-s 2 --downlink-log "$WORK/downlink.csv"
sleep 11
cut_at_ns=$(date +%s%N)
cut_link
sleep 2
restore_link
cut_ms=$((($(date +%s%N) - cut_at_ns) / 1000000))
wait "$PID_mcu_sim" || fail "gait-mcu-sim failed"
cat "$WORK/mcu_sim.log"
stop bridge
stop companion

read -r last_valid first_invalid next_valid <<< "$(downlink_outage "$WORK/downlink.csv")"
detection_ms=$(awk -v a="$last_valid" -v b="$first_invalid" 'BEGIN { printf "%.1f", b - a }')
recovery_ms=$(awk -v a="$last_valid" -v r="$next_valid" -v c="$cut_ms" 'BEGIN { printf "%.0f", r - a - c }')
echo "link cut for $cut_ms ms: last valid → first invalid ${detection_ms} ms (limit 100);" \
  "valid again ${recovery_ms} ms after the link returned (limit 1000)"
awk -v d="$detection_ms" 'BEGIN { exit !(d > 0 && d <= 100.0) }' || fail "no invalid frame within 100 ms of the cut"
awk -v r="$recovery_ms" -v n="$next_valid" 'BEGIN { exit !(n > 0 && r <= 1000) }' ||
  fail "no valid estimate within 1 s of the link returning"

recording=$(ls "$WORK"/recordings/*.mcap)
"$BUILD_DIR/tools/gait-export/gait-export" --summary $recording > "$WORK/summary.txt" || fail "recording unreadable"
cat "$WORK/summary.txt"
grep -q "complete" "$WORK/summary.txt" || fail "the recording is not complete"
"$BUILD_DIR/tools/gait-export/gait-export" $recording --out "$WORK/recorded.csv" --device-id right_shank > /dev/null ||
  fail "gait-export failed"
gap_s=$(awk -F, 'NR > 1 && $1 != "" { if (prev != "" && $1 - prev > gap) gap = $1 - prev; prev = $1 } END { print gap + 0 }' \
  "$WORK/recorded.csv")
echo "longest gap in the recorded IMU stream: $gap_s s"
awk -v g="$gap_s" 'BEGIN { exit !(g > 1.0 && g < 3.0) }' || fail "expected a gap of about 2 s, found $gap_s s"
echo "PASSED"

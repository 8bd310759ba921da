#!/usr/bin/env bash
# Bad input on the MCU link: corrupted frames (CRC), garbage bytes and lost
# samples (sequence gaps). The bridge and the services must count them,
# keep running, never answer a sample they did not receive, and go on
# answering the good ones.
source "$(dirname "$0")/lib.sh" "$1" "$2" 43

make_walk NW:2,LW:8,SA:4
start_services
"$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 --print-every-s 4 \
  --corrupt-every 97 --garbage-every 61 --drop-every 89 --uplink-log "$WORK/uplink.csv" \
  --downlink-log "$WORK/downlink.csv" > "$WORK/mcu-sim.log" 2>&1 || fail "gait-mcu-sim failed"
cat "$WORK/mcu-sim.log"
sleep 1.2  # one more status period, so the last counters are logged... and published
for name in bridge estimator classifier; do
  kill -0 "$(eval echo "\$PID_$name")" 2>/dev/null || fail "$name died"
done
stop bridge
stop estimator
stop classifier

grep -q "bad frame from the MCU: CRC-32 mismatch" "$WORK/bridge.log" || fail "CRC errors not reported"
grep -q "samples missing before seq" "$WORK/bridge.log" || fail "sequence gaps not reported by the bridge"
grep -q "(bridged)" "$WORK/estimator.log" || fail "the estimator did not bridge short gaps"
sent=$(awk -F, 'NR > 1 && $9 == 1 { n++ } END { print n }' "$WORK/uplink.csv")
not_delivered=$(awk -F, 'NR > 1 && $9 != 1 { print $1 }' "$WORK/uplink.csv" | sort -u)
answered_bad=$(awk -F, 'NR > 1 && $4 < 32768 { print $5 }' "$WORK/downlink.csv" | sort -u | comm -12 - <(echo "$not_delivered"))
[[ -z $answered_bad ]] || fail "answers for samples that never arrived: $answered_bad"
valid=$(awk -F, 'NR > 1 && $3 == 1 { n++ } END { print n + 0 }' "$WORK/downlink.csv")
echo "good samples sent: $sent, valid answers: $valid"
[[ $valid -gt $((sent * 80 / 100)) ]] || fail "fewer than 80 % of the good samples got a valid answer"
echo "PASSED"

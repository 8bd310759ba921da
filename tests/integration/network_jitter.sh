#!/usr/bin/env bash
# The two-host deployment over a link that delays every datagram between the
# hosts (tests/integration/delay_link: this kernel has no netem), 6 s per
# stretch: no delay; a uniform 0-5 ms and 0-10 ms jitter each way (datagrams
# may be reordered); 10 ms plus 0-10 ms each way, so that many round trips
# exceed the bridge's 30 ms; the 10 ms jitter with 5 % loss; no delay again.
# Reported per stretch as in the lossy-network test: samples answered valid
# at the MCU, only invalid, or not at all, and the valid answers' age.
# Asserted: no valid answer older than the bridge's max_age_ms (30 ms) by its
# stamp, at least 95 % valid without delay (also after the rest), and at
# least 90 % with the 10 ms jitter alone.
# Needs root and TUN devices: skips (77) without them.
source "$(dirname "$0")/lib.sh" "$1" "$2" 83
use_two_hosts_over_delay_link jitter

make_walk NW:2,LW:46
start companion ip netns exec "$NS_COMPANION" "$LAUNCH" companion --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/companion-logs" --calibration-file "$WORK/calibration.yaml" --no-live-view
start bridge ip netns exec "$NS_BRIDGE" "$LAUNCH" bridge --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/bridge-logs" --serial-device "$WORK/mcu"
start mcu_sim ip netns exec "$NS_BRIDGE" "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" \
  --start-delay-s 3 --linger-s 0.5 --print-every-s 0 --uplink-log "$WORK/uplink.csv" \
  --downlink-log "$WORK/downlink.csv"
sleep 9  # start-up, 2 s standing, 4 s walking
run_stretches 6 set_link none:0:0:0 jit-5ms:0:5:0 jit-10ms:0:10:0 10+10ms:10:10:0 jit+loss:0:10:5 none-after:0:0:0
wait "$PID_mcu_sim" || fail "gait-mcu-sim failed"
stop bridge
stop companion
stop delay_link
grep "delay_link: .* -> .*packets" "$WORK/delay_link.log"

python3 "$SOURCE_DIR/tests/integration/downlink_timeliness.py" "$WORK/uplink.csv" "$WORK/downlink.csv" \
  "${STRETCH_WINDOWS[@]}" --max-bridge-age-ms 30 | tee "$WORK/timeliness.txt" || fail "a valid answer was stale at the MCU"
valid_share() { awk -v w="$1" '$1 == w { gsub(/[(]/, "", $4); print $4 }' "$WORK/timeliness.txt"; }
for stretch in none none-after; do
  share=$(valid_share "$stretch")
  awk -v s="$share" 'BEGIN { exit !(s >= 95.0) }' || fail "only $share % valid without delay ($stretch)"
done
share=$(valid_share jit-10ms)
awk -v s="$share" 'BEGIN { exit !(s >= 90.0) }' || fail "only $share % valid with a 0-10 ms jitter"
echo "PASSED"

#!/usr/bin/env bash
# The two-host deployment with 1 %, 5 % and 20 % of the UDP datagrams between
# the hosts dropped (nftables in each namespace: this kernel has no netem),
# 6 s each, between 6 s without loss before and after. Reported per stretch:
# how many samples got a valid answer at the MCU, how many only invalid ones,
# how many none, and the valid answers' age at the MCU and by the bridge's
# stamp. Asserted: no valid answer older than the bridge's max_age_ms (30 ms)
# by its stamp, and without loss at least 95 % valid — also after the 20 %
# stretch. The age at the MCU is reported, not asserted: it adds the serial
# link, the bridge's read of it and the simulated MCU's own scheduling on a
# shared machine (once 116 ms more than the bridge's stamp, at 20 % loss).
# Needs root and nft: skips (77) without them.
source "$(dirname "$0")/lib.sh" "$1" "$2" 73
use_two_hosts lossy
command -v nft > /dev/null || skip_without_tool "packet loss needs nftables (apt install nftables)"

# set_loss PERMILLE: each namespace drops that share of the UDP datagrams it
# receives from the other (not its own loopback traffic).
set_loss() {
  local ns
  for ns in "$NS_BRIDGE" "$NS_COMPANION"; do
    ip netns exec "$ns" nft flush ruleset
    if [[ $1 -gt 0 ]]; then
      ip netns exec "$ns" nft -f - <<< "table inet lossy {
        chain input {
          type filter hook input priority 0; policy accept;
          iifname != \"lo\" meta l4proto udp numgen random mod 1000 < $1 drop
        }
      }"
    fi
  done
}

make_walk NW:2,LW:40
start companion ip netns exec "$NS_COMPANION" "$LAUNCH" companion --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/companion-logs" --calibration-file "$WORK/calibration.yaml" --no-live-view
start bridge ip netns exec "$NS_BRIDGE" "$LAUNCH" bridge --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/bridge-logs" --serial-device "$WORK/mcu"
start mcu_sim ip netns exec "$NS_BRIDGE" "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" \
  --start-delay-s 3 --linger-s 0.5 --print-every-s 0 --uplink-log "$WORK/uplink.csv" \
  --downlink-log "$WORK/downlink.csv"
sleep 9  # start-up, 2 s standing, 4 s walking
run_stretches 6 set_loss none:0 1%:10 5%:50 20%:200 none-after:0
wait "$PID_mcu_sim" || fail "gait-mcu-sim failed"
stop bridge
stop companion

python3 "$SOURCE_DIR/tests/integration/downlink_timeliness.py" "$WORK/uplink.csv" "$WORK/downlink.csv" \
  "${STRETCH_WINDOWS[@]}" --max-bridge-age-ms 30 | tee "$WORK/timeliness.txt" || fail "a valid answer was stale at the MCU"
for stretch in none none-after; do
  share=$(awk -v w="$stretch" '$1 == w { gsub(/[(]/, "", $4); print $4 }' "$WORK/timeliness.txt")
  awk -v s="$share" 'BEGIN { exit !(s >= 95.0) }' || fail "only $share % valid without loss ($stretch)"
done
echo "PASSED"

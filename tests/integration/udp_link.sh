#!/usr/bin/env bash
# The same pipeline with the MCU on UDP (an Ethernet MCU) on loopback, while
# a second "MCU" on another port sends frames of its own to the bridge: the
# bridge takes only the configured MCU's datagrams (the spoofer's are
# counted, named in a warning and dropped) and answers only the MCU.
# Then the link authenticated (link.auth_key_file, protocol version 2), with
# the attackers sending from the MCU's own address and port, one after the
# other (as a spoofed source address would): one with another key (every
# frame a MAC mismatch) and one without a key (version 1 frames, refused);
# then the MCU with the key, sending every 50th frame twice (the repeat
# refused as replayed), gets its answers.
source "$(dirname "$0")/lib.sh" "$1" "$2" 45

bridge_port=$((20000 + RANDOM % 20000))
mcu_port=$((bridge_port + 1))
awk -v listen="127.0.0.1:$bridge_port" -v mcu="127.0.0.1:$mcu_port" '
  /^link:/ { print "link:\n  udp:\n    listen: " listen "\n    mcu: " mcu; skip = 1; next }
  skip && /^[a-z]/ { skip = 0 }
  !skip { print }' "$WORK/sensor_bridge.yaml" > "$WORK/sensor_bridge_udp.yaml"

make_walk NW:2,LW:5,SA:4
start_estimator_and_classifier
start bridge "$BRIDGE" -c "$WORK/sensor_bridge_udp.yaml"
wait_for_log bridge "link: udp 127.0.0.1:$bridge_port"
spoofer_port=$((mcu_port + 1))
start spoofer "$MCU_SIM" --udp-bridge "127.0.0.1:$bridge_port" --udp-listen "127.0.0.1:$spoofer_port" \
  --recording "$WORK/walk.csv" --start-delay-s 3 --linger-s 0.3 --print-every-s 0 --period-offset-us 1000 \
  --uplink-log "$WORK/spoofer-uplink.csv"
"$MCU_SIM" --udp-bridge "127.0.0.1:$bridge_port" --udp-listen "127.0.0.1:$mcu_port" --recording "$WORK/walk.csv" \
  --start-delay-s 1.5 --linger-s 0.3 --print-every-s 0 --uplink-log "$WORK/uplink.csv" --period-offset-us 3500 \
  --downlink-log "$WORK/downlink.csv" > "$WORK/mcu-sim.log" 2>&1 || fail "gait-mcu-sim failed"
cat "$WORK/mcu-sim.log"
wait "$PID_spoofer" || fail "the spoofing gait-mcu-sim failed"
grep -q "datagram from 127.0.0.1:$spoofer_port, which is not the MCU (link.udp.mcu): dropped" "$WORK/bridge.log" ||
  fail "the bridge did not name the spoofer's datagrams"
grep -q "^downlink: 0 valid answers, 0 invalid answers" "$WORK/spoofer.log" ||
  fail "the bridge answered the spoofer: $(grep '^downlink:' "$WORK/spoofer.log")"
echo "spoofer on port $spoofer_port: $(grep '^uplink:' "$WORK/spoofer.log"); $(grep '^downlink:' "$WORK/spoofer.log")"
# Both started at their own time, on the same grid of 5 ms periods: 2.5 ms apart.
period_phase_us() { awk -F, 'NR > 1 { print ($10 % 5000000) / 1000 }' "$1" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
apart_us=$(awk -v a="$(period_phase_us "$WORK/spoofer-uplink.csv")" -v b="$(period_phase_us "$WORK/uplink.csv")" \
  'BEGIN { printf "%.0f", b - a }')
echo "--period-offset-us 1000 and 3500: the two send a median ${apart_us} us apart in each period"
awk -v d="$apart_us" 'BEGIN { exit !(d >= 2200 && d <= 2800) }' || fail "--period-offset-us: ${apart_us} us apart, not 2500"
stop bridge
stop estimator
stop classifier

check_against_batch "$WORK/sensor_bridge_udp.yaml" 540  # 2 s standing, the start of walking

(umask 077 && openssl rand -hex 32 > "$WORK/mcu-link.key" && openssl rand -hex 32 > "$WORK/other.key")
sed "s|^link:|link:\n  auth_key_file: $WORK/mcu-link.key|" "$WORK/sensor_bridge_udp.yaml" > "$WORK/sensor_bridge_auth.yaml"
"$GAIT_SIM" --out "$WORK/short.csv" --sequence NW:0.5,LW:1.5 --seed 5 > /dev/null
"$GAIT_SIM" --out "$WORK/walk-auth.csv" --sequence NW:2,LW:4 --seed 11 --stride-s 1.08 --angle-scale 1.03 > /dev/null
start_estimator_and_classifier
start bridge "$BRIDGE" -c "$WORK/sensor_bridge_auth.yaml"
wait_for_log bridge "frames authenticated (protocol version 2"
attack() {  # NAME [gait-mcu-sim options...]: a short walk from the MCU's address and port
  local name=$1
  shift
  "$MCU_SIM" --udp-bridge "127.0.0.1:$bridge_port" --udp-listen "127.0.0.1:$mcu_port" --recording "$WORK/short.csv" \
    --start-delay-s 0.2 --linger-s 0.2 --print-every-s 0 "$@" > "$WORK/$name.log" 2>&1 || fail "$name: gait-mcu-sim failed"
  grep -q "^downlink: 0 valid answers, 0 invalid answers" "$WORK/$name.log" ||
    fail "$name got answers: $(grep '^downlink:' "$WORK/$name.log")"
  echo "$name: $(grep '^uplink:' "$WORK/$name.log"); $(grep '^downlink:' "$WORK/$name.log")"
}
attack other-key --auth-key-file "$WORK/other.key"
attack no-key
"$MCU_SIM" --udp-bridge "127.0.0.1:$bridge_port" --udp-listen "127.0.0.1:$mcu_port" --recording "$WORK/walk-auth.csv" \
  --start-delay-s 0.5 --linger-s 0.3 --print-every-s 0 --auth-key-file "$WORK/mcu-link.key" --replay-every 50 \
  > "$WORK/mcu-sim-auth.log" 2>&1 || fail "gait-mcu-sim with the key failed"
stop bridge
stop estimator
stop classifier
grep -A3 "^downlink:" "$WORK/mcu-sim-auth.log"
for reason in "MAC mismatch: another link key, or a forged frame" \
  "frame without a MAC (version 1) on an authenticated link" \
  "counter not above the last accepted frame's: a replayed frame"; do
  grep -q "bad frame from the MCU: $reason" "$WORK/bridge.log" || fail "the bridge did not report '$reason'"
done
valid=$(sed -n 's/^downlink: \([0-9]*\) valid answers.*/\1/p' "$WORK/mcu-sim-auth.log")
walking=$(($(wc -l < "$WORK/walk-auth.csv") - 1 - 540))
[[ ${valid:-0} -gt $((walking * 8 / 10)) ]] || fail "the MCU with the key got only ${valid:-0} valid answers"
grep -q "^downlink: .* 0 bad frames" "$WORK/mcu-sim-auth.log" || fail "the MCU refused the bridge's authenticated frames"
echo "PASSED"

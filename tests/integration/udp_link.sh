#!/usr/bin/env bash
# The same pipeline with the MCU on UDP (an Ethernet MCU) on loopback, while
# a second "MCU" on another port sends frames of its own to the bridge: the
# bridge takes only the configured MCU's datagrams (the spoofer's are
# counted, named in a warning and dropped) and answers only the MCU.
source "$(dirname "$0")/lib.sh" "$1" "$2" 45

bridge_port=$((20000 + RANDOM % 20000))
mcu_port=$((bridge_port + 1))
awk -v listen="127.0.0.1:$bridge_port" -v mcu="127.0.0.1:$mcu_port" '
  /^link:/ { print "link:\n  udp:\n    listen: " listen "\n    mcu: " mcu; skip = 1; next }
  skip && /^[a-z]/ { skip = 0 }
  !skip { print }' "$WORK/sensor_bridge.yaml" > "$WORK/sensor_bridge_udp.yaml"

make_walk NW:2,LW:5,SA:4
start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml"
start bridge "$BRIDGE" -c "$WORK/sensor_bridge_udp.yaml"
wait_for_log estimator "running:"
wait_for_log classifier "running:"
wait_for_log bridge "link: udp 127.0.0.1:$bridge_port"
spoofer_port=$((mcu_port + 1))
start spoofer "$MCU_SIM" --udp-bridge "127.0.0.1:$bridge_port" --udp-listen "127.0.0.1:$spoofer_port" \
  --recording "$WORK/walk.csv" --start-delay-s 3 --linger-s 0.3 --print-every-s 0
"$MCU_SIM" --udp-bridge "127.0.0.1:$bridge_port" --udp-listen "127.0.0.1:$mcu_port" --recording "$WORK/walk.csv" \
  --start-delay-s 1.5 --linger-s 0.3 --print-every-s 0 --uplink-log "$WORK/uplink.csv" \
  --downlink-log "$WORK/downlink.csv" > "$WORK/mcu-sim.log" 2>&1 || fail "gait-mcu-sim failed"
cat "$WORK/mcu-sim.log"
wait "$PID_spoofer" || fail "the spoofing gait-mcu-sim failed"
grep -q "datagram from 127.0.0.1:$spoofer_port, which is not the MCU (link.udp.mcu): dropped" "$WORK/bridge.log" ||
  fail "the bridge did not name the spoofer's datagrams"
grep -q "^downlink: 0 valid answers, 0 invalid answers" "$WORK/spoofer.log" ||
  fail "the bridge answered the spoofer: $(grep '^downlink:' "$WORK/spoofer.log")"
echo "spoofer on port $spoofer_port: $(grep '^uplink:' "$WORK/spoofer.log"); $(grep '^downlink:' "$WORK/spoofer.log")"
stop bridge
stop estimator
stop classifier

check_against_batch "$WORK/sensor_bridge_udp.yaml" 540  # 2 s standing, the start of walking
echo "PASSED"

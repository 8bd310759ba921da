#!/usr/bin/env bash
# Applications that are not gaitdds read its estimates over the wire: the
# services run as the two-host deployment (bridge and companion in their own
# network namespaces, joined by a veth pair), and in the bridge's namespace
#   * an Eclipse Cyclone DDS subscriber (tests/interop/cyclonedds, types from
#     Cyclone's idlc on idl/gaitdds.idl) and
#   * examples/gait_listener (Fast DDS and the gaitdds types package only)
# read gait/phase and gait/mode from the estimator and classifier in the
# companion's namespace. Every valid answer the MCU got must have reached the
# Cyclone subscriber with the same values. Needs root (ip netns) and
# cyclonedds-dev: skips (77) without them.
source "$(dirname "$0")/lib.sh" "$1" "$2" 57
CYCLONE_SUBSCRIBER=$BUILD_DIR/tests/interop/cyclonedds/gait_subscriber
LISTENER=$BUILD_DIR/examples/gait_listener/gait_listener
if [[ ! -x $CYCLONE_SUBSCRIBER ]]; then
  skip_without_tool "Cyclone DDS subscriber not built (install cyclonedds-dev and re-run cmake)"
fi
use_two_hosts interop

# Cyclone on the veth interface only (the namespace has nothing else but lo).
export CYCLONEDDS_URI='<General><Interfaces><NetworkInterface name="veth-bridge"/></Interfaces></General>'
make_walk NW:2,LW:10
start cyclone ip netns exec "$NS_BRIDGE" "$CYCLONE_SUBSCRIBER" "$DOMAIN_ID" 22 "$WORK/cyclone-phase.csv" \
  "$WORK/cyclone-mode.csv"
start listener ip netns exec "$NS_BRIDGE" "$LISTENER" --domain "$DOMAIN_ID" --seconds 22 --print-every 400
start companion ip netns exec "$NS_COMPANION" "$LAUNCH" companion --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/companion-logs" --calibration-file "$WORK/calibration.yaml"
start bridge ip netns exec "$NS_BRIDGE" "$LAUNCH" bridge --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/bridge-logs" --serial-device "$WORK/mcu"
wait_for_log cyclone "reading gait/phase"
wait_for_log listener "reading gait/phase"
ip netns exec "$NS_BRIDGE" "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 4 \
  --linger-s 0.5 --print-every-s 4 --downlink-log "$WORK/downlink.csv" > "$WORK/mcu_sim.log" 2>&1 ||
  fail "gait-mcu-sim failed"
cat "$WORK/mcu_sim.log"
wait "$PID_cyclone" || fail "the Cyclone DDS subscriber got no valid estimate"
wait "$PID_listener" || fail "gait_listener failed"
cat "$WORK/cyclone.log" "$WORK/listener.log"
stop bridge
stop companion

/usr/bin/python3 "$SOURCE_DIR/tests/integration/cyclone_received.py" "$WORK/downlink.csv" \
  "$WORK/cyclone-phase.csv" "$WORK/cyclone-mode.csv" || fail "the Cyclone DDS subscriber did not receive what the bridge did"
listener_valid=$(sed -n 's/^gait_listener: gait\/phase [0-9]* samples (\([0-9]*\) valid).*/\1/p' "$WORK/listener.log")
[[ ${listener_valid:-0} -gt 1000 ]] || fail "gait_listener received only ${listener_valid:-0} valid gait/phase samples"
# Started before the services and reading reliably: nothing missing from the first sample on.
for topic in phase mode; do
  grep -q "^gait_listener: gait/$topic [0-9]* samples ([0-9]* valid), 0 missing between them" "$WORK/listener.log" ||
    fail "gait_listener missed gait/$topic samples"
done
echo "PASSED"

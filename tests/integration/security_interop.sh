#!/usr/bin/env bash
# DDS Security across vendors, in the two-host deployment (bridge and
# companion in their own network namespaces, joined by a veth pair):
#  1. open: an Eclipse Cyclone DDS attacker without credentials
#     (tests/interop/cyclonedds/gait_forger, answering every gait/imu sample
#     with phase 50 %, slope +30°, stair ascent) reads the samples and its
#     estimates reach the bridge, which raises its second-publisher alarm
#     (so the test would see an attack that works);
#  2. secured (deploy/launch.sh --secure): the same attacker reads nothing and
#     nothing of it reaches the MCU. A Cyclone DDS subscriber holding the
#     read-only listener identity (deploy/security/cyclonedds-config.sh)
#     authenticates with a Fast DDS 2.9 participant only when Cyclone begins
#     the handshake: when Fast DDS begins it (which side does depends on the
#     participants' random GUIDs), Cyclone 0.10 cannot read Fast DDS's
#     Diffie-Hellman public key (raw bytes where Cyclone expects an ASN.1
#     integer) and logs "Failed to convert octet sequence to ASN1 integer"
#     (docs/security.md). So: on every topic it received, it got every valid
#     answer the MCU got with the same values, and for every topic it did not
#     receive, its log shows that failure.
# Needs root (ip netns) and cyclonedds-dev: skips (77) without them.
source "$(dirname "$0")/lib.sh" "$1" "$2" 69
CYCLONE_DIR=$BUILD_DIR/tests/interop/cyclonedds
if [[ ! -x $CYCLONE_DIR/gait_subscriber || ! -x $CYCLONE_DIR/gait_forger ]]; then
  skip_without_tool "Cyclone DDS programs not built (install cyclonedds-dev and re-run cmake)"
fi
use_two_hosts secinterop

make_walk NW:2,LW:5
chmod 700 "$WORK"
"$SOURCE_DIR/deploy/security/make-identities.sh" "$WORK/identities" --days 1 > "$WORK/identities.log" ||
  fail "make-identities.sh failed"
CYCLONE_OPEN='<General><Interfaces><NetworkInterface name="veth-bridge"/></Interfaces></General>'
"$SOURCE_DIR/deploy/security/cyclonedds-config.sh" "$WORK/identities" --role listener --interface veth-bridge \
  > "$WORK/cyclone-listener.xml" || fail "cyclonedds-config.sh failed"

run_walk() {  # NAME [launch args...]: the deployment, the Cyclone forger and the MCU over one walk
  local name=$1
  shift
  start "${name}_forger" ip netns exec "$NS_BRIDGE" env CYCLONEDDS_URI="$CYCLONE_OPEN" "$CYCLONE_DIR/gait_forger" \
    "$DOMAIN_ID" 15
  start "${name}_companion" ip netns exec "$NS_COMPANION" "$LAUNCH" companion --config-dir "$WORK" \
    --bin-dir "$BUILD_DIR" --log-dir "$WORK/$name-companion-logs" --calibration-file "$WORK/calibration.yaml" "$@"
  start "${name}_bridge" ip netns exec "$NS_BRIDGE" "$LAUNCH" bridge --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
    --log-dir "$WORK/$name-bridge-logs" --serial-device "$WORK/mcu" "$@"
  # The walk starts once the services have found each other: the classifier holds the estimator's
  # calibration and the bridge has matched both estimate publishers. On a loaded machine secured
  # participants took longer than the walk to authenticate each other.
  wait_for_log "$name-companion-logs/classifier" "normalisation from gait/calibration" 40
  wait_for_log "$name-bridge-logs/sensor_bridge" "matched a gait/phase publisher" 40
  wait_for_log "$name-bridge-logs/sensor_bridge" "matched a gait/mode publisher" 40
  ip netns exec "$NS_BRIDGE" "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1 \
    --linger-s 0.5 --print-every-s 4 --downlink-log "$WORK/$name-downlink.csv" > "$WORK/$name-mcu-sim.log" 2>&1 ||
    fail "gait-mcu-sim failed"
  stop "${name}_bridge"
  stop "${name}_companion"
  local pid_var="PID_${name}_forger"
  wait "${!pid_var}" || fail "the Cyclone DDS forger failed"
}

forger_read() {  # NAME → gait/imu samples the Cyclone forger received
  sed -n 's/^gait_forger: received \([0-9]*\) gait\/imu.*/\1/p' "$WORK/$1_forger.log"
}
report() {  # NAME
  echo "$1: $(tail -n 1 "$WORK/$1_forger.log")"
  echo "$1: $(valid_frames "$WORK/$1-downlink.csv") valid frames," \
    "$(untrusted_frames "$WORK/$1-downlink.csv") with 'publisher lost or duplicated'," \
    "$(forged_valid "$WORK/$1-downlink.csv") forged valid"
}

run_walk open
report open
[[ $(forger_read open) -gt 800 ]] || fail "without security the Cyclone forger should read the IMU samples"
grep -q "ALARM: a second publisher on gait/" "$WORK/open-bridge-logs/sensor_bridge.log" ||
  fail "without security the bridge should have seen the Cyclone forger's estimates"
[[ $(forged_valid "$WORK/open-downlink.csv") -eq 0 ]] || fail "forged values reached the MCU as valid"

start cyclone ip netns exec "$NS_BRIDGE" env CYCLONEDDS_URI="file://$WORK/cyclone-listener.xml" \
  "$CYCLONE_DIR/gait_subscriber" "$DOMAIN_ID" 21 "$WORK/cyclone-phase.csv" "$WORK/cyclone-mode.csv"
wait_for_log cyclone "reading gait/phase"
run_walk secure --secure "$WORK/identities"
wait "$PID_cyclone" || true  # exit 1 when a topic delivered nothing: judged below
handshake_failures=$(grep -c "handshake reply failed: Failed to convert octet sequence to ASN1 integer" \
  "$WORK/cyclone.log" || true)
echo "Cyclone DDS listener: $(tail -n 1 "$WORK/cyclone.log");" \
  "$handshake_failures failed handshakes (Fast DDS's DH key encoding)"
report secure
[[ $(forger_read secure) -eq 0 ]] || fail "with security the Cyclone forger read gait/imu samples"
! grep -q "ALARM: a second publisher" "$WORK/secure-bridge-logs/sensor_bridge.log" ||
  fail "with security the Cyclone forger reached the bridge"
[[ $(forged_valid "$WORK/secure-downlink.csv") -eq 0 ]] || fail "forged values reached the MCU"
/usr/bin/python3 "$SOURCE_DIR/tests/integration/cyclone_received.py" "$WORK/secure-downlink.csv" \
  "$WORK/cyclone-phase.csv" "$WORK/cyclone-mode.csv" --received-topics-only ||
  fail "the Cyclone DDS listener did not receive what the bridge did on the topics it could read"
for topic in phase mode; do
  if [[ $(awk -F, 'NR > 1 && $4 == 1' "$WORK/cyclone-$topic.csv" | wc -l) -eq 0 && $handshake_failures -eq 0 ]]; then
    fail "the Cyclone DDS listener read no gait/$topic and no handshake failed: a new failure"
  fi
done
echo "PASSED"

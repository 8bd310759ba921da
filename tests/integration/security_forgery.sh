#!/usr/bin/env bash
# An attacker on the same network as the pipeline (tests/integration/forger:
# a Fast DDS participant without credentials that answers every gait/imu
# sample with a forged "valid" estimate: phase 50 %, slope +30°, stair
# ascent). Without DDS Security it reads the samples and its estimates reach
# the bridge, which raises its second-publisher alarm instead of sending them
# (so the test would see an attack that works). With DDS Security it reads
# nothing and nothing of it reaches the MCU, and the walk is answered as
# without it.
source "$(dirname "$0")/lib.sh" "$1" "$2" 61
FORGER=$BUILD_DIR/tests/forger
PROFILES=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml

make_walk NW:2,LW:6
chmod 700 "$WORK"
"$SOURCE_DIR/deploy/security/make-identities.sh" "$WORK/identities" --days 1 > "$WORK/identities.log" ||
  fail "make-identities.sh failed"

run_walk() {  # NAME [service args...]: the pipeline and the forger over one walk
  local name=$1
  shift
  start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml" "$@"
  start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml" "$@"
  start bridge "$BRIDGE" -c "$WORK/sensor_bridge.yaml" --serial-device "$WORK/mcu" "$@"
  wait_for_log estimator "running:"
  wait_for_log classifier "running:"
  wait_for_log bridge "link:"
  start forger "$FORGER" --domain "$DOMAIN_ID" --profiles-file "$PROFILES" --duration-s 11
  "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 --print-every-s 4 \
    --downlink-log "$WORK/$name-downlink.csv" > "$WORK/$name-mcu-sim.log" 2>&1 || fail "gait-mcu-sim failed"
  wait "$PID_forger" || fail "the forger failed"
  stop bridge
  stop estimator
  stop classifier
  cp "$WORK/bridge.log" "$WORK/$name-bridge.log"
  cp "$WORK/forger.log" "$WORK/$name-forger.log"
}

forger_read() {  # NAME → gait/imu samples the forger received
  sed -n 's/^forger: received \([0-9]*\) gait\/imu.*/\1/p' "$WORK/$1-forger.log"
}

run_walk insecure
echo "insecure: $(cat "$WORK/insecure-forger.log")"
echo "insecure: $(valid_frames "$WORK/insecure-downlink.csv") valid frames," \
  "$(untrusted_frames "$WORK/insecure-downlink.csv") with 'publisher lost or duplicated'," \
  "$(forged_valid "$WORK/insecure-downlink.csv") forged valid"
[[ $(forger_read insecure) -gt 1000 ]] || fail "without security the forger should read the IMU samples"
grep -q "ALARM: a second publisher on gait/phase" "$WORK/insecure-bridge.log" ||
  fail "without security the bridge should have seen the forger's estimates"
[[ $(untrusted_frames "$WORK/insecure-downlink.csv") -gt 100 ]] ||
  fail "the second publisher should make the downlink invalid"
[[ $(forged_valid "$WORK/insecure-downlink.csv") -eq 0 ]] || fail "forged values reached the MCU as valid"

run_walk secure --security-dir "$WORK/identities" --participant-profile gaitdds_participant_secure
echo "secure:   $(cat "$WORK/secure-forger.log")"
echo "secure:   $(valid_frames "$WORK/secure-downlink.csv") valid frames," \
  "$(untrusted_frames "$WORK/secure-downlink.csv") with 'publisher lost or duplicated'," \
  "$(forged_valid "$WORK/secure-downlink.csv") forged valid"
[[ $(forger_read secure) -eq 0 ]] || fail "with security the forger read gait/imu samples"
! grep -q "ALARM: a second publisher" "$WORK/secure-bridge.log" || fail "with security the forger reached the bridge"
[[ $(forged_valid "$WORK/secure-downlink.csv") -eq 0 ]] || fail "forged values reached the MCU"
sent=$(($(wc -l < "$WORK/walk.csv") - 1))
walking=$((sent - 400))  # after 2 s standing
[[ $(valid_frames "$WORK/secure-downlink.csv") -gt $((walking * 70 / 100)) ]] ||
  fail "secured, fewer than 70 % of the walking samples got a valid answer"
echo "PASSED"

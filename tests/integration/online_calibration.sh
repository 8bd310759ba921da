#!/usr/bin/env bash
# Online calibration through DDS: the estimator calibrates from the first
# level walking, saves the result and publishes it (transient-local); a
# classifier that starts only afterwards still gets it, answers turn valid,
# and the next estimator start loads the saved file.
source "$(dirname "$0")/lib.sh" "$1" "$2" 46

make_walk NW:2,LW:14,SA:4
rm "$WORK/calibration.yaml"  # no offline calibration: it has to come from walking
sed -i "s|online_walking_s: 20|online_walking_s: 5|" "$WORK/estimator.yaml"
start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
start bridge "$BRIDGE" -c "$WORK/sensor_bridge.yaml" --serial-device "$WORK/mcu"
wait_for_log estimator "running:"
wait_for_log bridge "link:"
start mcu_sim "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.0 --linger-s 0.3 \
  --print-every-s 2 --downlink-log "$WORK/downlink.csv"
wait_for_log estimator "online calibration complete" 15
start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml"  # a late joiner
wait_for_log classifier "normalisation from gait/calibration" 5
wait "$PID_mcu_sim" || fail "gait-mcu-sim failed"
cat "$WORK/mcu_sim.log"
stop bridge
stop classifier
stop estimator

grep -q "source: online" "$WORK/calibration.yaml" || fail "the online calibration was not saved"
valid=$(awk -F, 'NR > 1 && $3 == 1 { n++ } END { print n + 0 }' "$WORK/downlink.csv")
echo "valid answers after the late classifier joined: $valid"
[[ $valid -gt 400 ]] || fail "only $valid valid answers"

start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
start bridge "$BRIDGE" -c "$WORK/sensor_bridge.yaml" --serial-device "$WORK/mcu"
wait_for_log estimator "running:"
wait_for_log bridge "link:"
"$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.0 --linger-s 0.1 --print-every-s 0 \
  --speed 4 > /dev/null 2>&1 || fail "second gait-mcu-sim failed"
wait_for_log estimator "normalisation from $WORK/calibration.yaml" 2
echo "PASSED"

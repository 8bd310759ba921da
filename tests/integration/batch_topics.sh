#!/usr/bin/env bash
# A bridge serving two devices with batch_topics: it publishes gait/imu_batch
# and no gait/imu, the estimator and the classifier answer on
# gait/phase_batch and gait/mode_batch, and the recorder files every batched
# sample on its own topic's channel. Every sample of both devices is
# answered once at the MCU and every valid answer equals the offline
# pipeline; the recording holds one gait/imu, gait/phase and gait/mode
# message per sample of each device. Then a forger publishes one-by-one
# gait/phase for a device whose answers come in batches: the bridge raises
# its alarm and sends the device's frames invalid.
source "$(dirname "$0")/lib.sh" "$1" "$2" 87
RECORDER=$BUILD_DIR/services/recorder/recorder
EXPORT=$BUILD_DIR/tools/gait-export/gait-export
FORGER=$BUILD_DIR/tests/forger

bridge_port=$((20000 + RANDOM % 20000))
make_walk NW:2,LW:5,SA:4
# The same walk on the second device (gait-mcu-sim --devices 2 sends it twice), and its calibration.
sed -n '/^  - device_id: right_shank/,$p' "$WORK/calibration.yaml" | sed 's/device_id: right_shank/device_id: left_shank/' \
  > "$WORK/left_shank.yaml"
cat "$WORK/left_shank.yaml" >> "$WORK/calibration.yaml"
awk -v listen="127.0.0.1:$bridge_port" '
  /^link:/ { print "link:\n  udp:\n    listen: " listen; skip = 1; next }
  /^devices:/ { skip = 0; print; print "  - {index: 1, device_id: left_shank, mounting: {anterior: +x, proximal: +y, right: +z}," \
                              " acc_range_g: 16, gyro_range_dps: 2000}"; next }
  /^batch_topics:/ { print "batch_topics: true"; next }
  skip && /^[a-z]/ { skip = 0 }
  !skip { print }' "$WORK/sensor_bridge.yaml" > "$WORK/sensor_bridge_batches.yaml"
grep -q '^batch_topics: true' "$WORK/sensor_bridge_batches.yaml" || fail "no batch_topics in the shipped sensor_bridge.yaml"

start_estimator_and_classifier
start recorder "$RECORDER" -c "$WORK/recorder.yaml" -o "$WORK/recordings"
wait_for_log recorder "recording to"
start bridge "$BRIDGE" -c "$WORK/sensor_bridge_batches.yaml"
wait_for_log bridge "gait/imu in batches"
"$MCU_SIM" --udp-bridge "127.0.0.1:$bridge_port" --recording "$WORK/walk.csv" --devices 2 --start-delay-s 1.5 \
  --linger-s 0.3 --print-every-s 0 --uplink-log "$WORK/uplink.csv" --downlink-log "$WORK/downlink.csv" \
  > "$WORK/mcu-sim.log" 2>&1 || fail "gait-mcu-sim failed"
cat "$WORK/mcu-sim.log"

# Both devices: every sample answered once, every valid answer = the offline pipeline.
sent=$(($(wc -l < "$WORK/uplink.csv") - 1))
for index in 0 1; do
  "$CHECK_DOWNLINK" --uplink-log "$WORK/uplink.csv" --downlink-log "$WORK/downlink.csv" --device-index "$index" \
    --bridge-config "$WORK/sensor_bridge_batches.yaml" --calibration "$WORK/calibration.yaml" \
    --estimator "$MODELS/estimator.model" --classifier "$MODELS/classifier.model" \
    --min-valid $((sent - 540 - sent / 200)) || fail "device $index: the downlink differs from the offline pipeline"
done

stop bridge
stop estimator
stop classifier
sleep 0.5
stop recorder

# The bridge sent both devices' samples of a period together, at least some of the time.
read -r published batches < <(sed -n 's/.*gait\/imu_batch: \([0-9]*\) samples in \([0-9]*\) batches.*/\1 \2/p' \
  "$WORK/bridge.log") || true
echo "gait/imu_batch: ${published:-0} samples in ${batches:-0} batches"
[[ ${batches:-0} -gt 0 && ${published:-0} -gt ${batches:-0} ]] || fail "no batch held more than one sample"

# The recording: one message per sample and device on gait/imu, gait/phase and gait/mode.
recording=$(ls "$WORK"/recordings/*.mcap | head -1)
"$EXPORT" "$recording" --summary | tee "$WORK/summary.txt"
for topic in gait/imu gait/phase gait/mode; do
  count=$(awk -v t="$topic" '$1 == t { print $NF }' "$WORK/summary.txt")
  [[ ${count:-0} -eq $((2 * sent)) ]] || fail "$topic: ${count:-0} messages recorded, $((2 * sent)) samples sent"
done
for device in right_shank left_shank; do
  "$EXPORT" "$recording" --device-id "$device" --estimates --out "$WORK/answers-$device.csv" ||
    fail "gait-export --estimates --device-id $device failed"
  [[ $(($(wc -l < "$WORK/answers-$device.csv") - 1)) -eq $sent ]] || fail "$device: not one row of answers per sample"
done
echo "PASS: the recorder filed every batched sample and answer on its own topic"

# A forger answering the batched samples one by one on gait/phase: a second publisher for each device.
start_estimator_and_classifier
start bridge "$BRIDGE" -c "$WORK/sensor_bridge_batches.yaml"
wait_for_log bridge "gait/imu in batches"
start forger "$FORGER" --domain "$DOMAIN_ID" --profiles-file "$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml" \
  --publish phase --duration-s 8
"$MCU_SIM" --udp-bridge "127.0.0.1:$bridge_port" --recording "$WORK/walk.csv" --devices 2 --start-delay-s 1.5 \
  --linger-s 0.3 --print-every-s 0 --downlink-log "$WORK/forged-downlink.csv" > "$WORK/forged-mcu-sim.log" 2>&1 ||
  fail "gait-mcu-sim failed"
wait "$PID_forger" || fail "the forger failed"
stop bridge
stop estimator
stop classifier
cat "$WORK/forger.log"
grep -q "^forger: received [1-9][0-9]* gait/imu" "$WORK/forger.log" || fail "the forger read no batched sample"
grep -q "ALARM: a second publisher on gait/phase for right_shank" "$WORK/bridge.log" ||
  fail "the bridge did not raise the alarm for one-by-one answers beside the batched ones"
forged=$(awk -F, 'NR > 1 && $3 == 1 && $6 + 0 == 50 && $7 + 0 == 30' "$WORK/forged-downlink.csv" | wc -l)
[[ $forged -eq 0 ]] || fail "$forged forged answers reached the MCU as valid"
echo "PASS: one-by-one gait/phase answers beside the batched ones raise the bridge's alarm; none reached the MCU valid"
echo "PASSED"

#!/usr/bin/env bash
# Every malformed input a service can meet at start-up (docs/services.md
# lists these cases): each must exit 2 with exactly one error line that names
# the file and, where there is one, the field. Prints the table of cases.
# A broken calibration file is the exception: the service starts without it.
source "$(dirname "$0")/lib.sh" "$1" "$2" 55
RECORDER=$BUILD_DIR/services/recorder/recorder
cd "$WORK"
rows=()

# expect_refusal SERVICE_BINARY "what is wrong" "text the error must contain" ARGS...
expect_refusal() {
  local binary=$1 case_name=$2 text=$3
  shift 3
  local rc=0
  timeout 20 "$binary" "$@" > out.txt 2>&1 || rc=$?
  local errors
  errors=$(grep -c " error: " out.txt || true)
  [[ $rc -eq 2 ]] || fail "$case_name: $(basename "$binary") exited $rc, expected 2: $(cat out.txt)"
  [[ $errors -eq 1 ]] || fail "$case_name: $errors error lines, expected one: $(cat out.txt)"
  grep " error: " out.txt | grep -qF -- "$text" || fail "$case_name: the error does not say '$text': $(cat out.txt)"
  local message
  message=$(grep " error: " out.txt | sed 's/^[0-9-]* [0-9:.]* [a-z_]* error: //; s|'"$WORK"'/||g; s|'"$SOURCE_DIR"'/||g')
  rows+=("| \`$(basename "$binary")\` | $case_name | \`$message\` |")
}
edit() {  # FILE SED_EXPRESSION → FILE-edited.yaml
  sed "$2" "$1" > "${1%.yaml}-edited.yaml"
}

expect_refusal "$ESTIMATOR" "configuration file missing" "absent.yaml: cannot open configuration file" -c absent.yaml
edit estimator.yaml 's|^model: .*|model: [unclosed|'
expect_refusal "$ESTIMATOR" "YAML syntax error" "estimator-edited.yaml:10: not valid YAML" -c estimator-edited.yaml
edit estimator.yaml 's|^model:|modle:|'
expect_refusal "$ESTIMATOR" "misspelt field" "estimator-edited.yaml: modle: unknown field" -c estimator-edited.yaml
edit classifier.yaml '/^model:/d'
expect_refusal "$CLASSIFIER" "required field missing" "classifier-edited.yaml: model: missing" -c classifier-edited.yaml
edit sensor_bridge.yaml 's|^status_period_ms: .*|status_period_ms: many|'
expect_refusal "$BRIDGE" "field of the wrong type" "sensor_bridge-edited.yaml: status_period_ms: has the wrong type" \
  -c sensor_bridge-edited.yaml
edit sensor_bridge.yaml 's|^log_level: .*|log_level: loud|'
expect_refusal "$BRIDGE" "value out of its set" "sensor_bridge-edited.yaml: log_level: must be" -c sensor_bridge-edited.yaml
edit sensor_bridge.yaml 's|mounting: .*|mounting: {anterior: +q, proximal: +y, right: +z}|'
expect_refusal "$BRIDGE" "bad mounting axis" "sensor_bridge-edited.yaml: devices[0].mounting: mounting axis '+q'" \
  -c sensor_bridge-edited.yaml
edit recorder.yaml 's|rotate_mb: [0-9]*|rotate_mb: -1|'
expect_refusal "$RECORDER" "value out of range" "recorder-edited.yaml: files.rotate_mb: must be >= 0.01" -c recorder-edited.yaml
head -c 300 "$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml" > broken.xml
expect_refusal "$ESTIMATOR" "QoS XML broken (cut short)" "broken.xml: Fast DDS rejected the XML profiles" \
  -c estimator.yaml --profiles-file "$WORK/broken.xml"
expect_refusal "$CLASSIFIER" "QoS XML missing" "absent.xml: QoS profiles file not found" \
  -c classifier.yaml --profiles-file "$WORK/absent.xml"
expect_refusal "$RECORDER" "participant profile not in the XML" "gaitdds_profiles.xml: dds.participant_profile: no participant profile 'nope'" \
  -c recorder.yaml --participant-profile nope
edit estimator.yaml "s|^model: .*|model: $WORK/absent.model|"
expect_refusal "$ESTIMATOR" "model file missing" "absent.model: cannot open model file" -c estimator-edited.yaml
cp "$MODELS/estimator.model" corrupted.model
printf '\x55' | dd of=corrupted.model bs=1 seek=5000 conv=notrunc 2> /dev/null
edit estimator.yaml "s|^model: .*|model: $WORK/corrupted.model|"
expect_refusal "$ESTIMATOR" "model file corrupted (one byte)" "corrupted.model: weights.crc32: checksum mismatch" \
  -c estimator-edited.yaml
edit estimator.yaml "s|^model: .*|model: $MODELS/classifier.model|"
expect_refusal "$ESTIMATOR" "model of the wrong kind" "classifier.model: kind: the model is 'classifier'" \
  -c estimator-edited.yaml
edit sensor_bridge.yaml 's|deadline_ms: [0-9]*|deadline_ms: 60000|'
expect_refusal "$BRIDGE" "safety setting beyond its bound" "sensor_bridge-edited.yaml: downlink.deadline_ms: must be 1..50 ms, got 60000" \
  -c sensor_bridge-edited.yaml
# The estimates' lifespan against max_age: 20 ms would drop answers the gate
# (30 ms) still accepts.
sed 's|<nanosec>50000000</nanosec></duration></lifespan>|<nanosec>20000000</nanosec></duration></lifespan>|' \
  "$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml" > short-lifespan.xml
expect_refusal "$BRIDGE" "QoS lifespan shorter than max_age" \
  "short-lifespan.xml: estimate_writer lifespan: 20 ms, must be between downlink.max_age_ms (30) and 50 ms" \
  -c sensor_bridge.yaml --profiles-file "$WORK/short-lifespan.xml"

# A calibration file the service cannot use is not a reason to stop: it is
# kept aside, the devices calibrate online, and the status says so.
echo "devices: [oops" > calibration-broken.yaml
timeout 20 "$ESTIMATOR" -c estimator.yaml --calibration-file "$WORK/calibration-broken.yaml" > broken-calibration.txt 2>&1 &
estimator=$!
deadline=$((SECONDS + 15))
until grep -q "calibration file refused: .*calibration-broken.yaml:2: not valid YAML.*calibrating online" \
  broken-calibration.txt 2> /dev/null; do
  [[ $SECONDS -lt $deadline ]] || fail "the estimator did not start on a broken calibration file: $(cat broken-calibration.txt)"
  sleep 0.1
done
kill -TERM "$estimator"
rc=0
wait "$estimator" || rc=$?
[[ $rc -eq 0 ]] || fail "the estimator on a broken calibration file exited $rc: $(cat broken-calibration.txt)"
[[ ! -e calibration-broken.yaml ]] || fail "the broken calibration file is still in place"
ls calibration-broken.yaml.refused-* > /dev/null 2>&1 || fail "the broken calibration file was not kept aside"
echo "PASS: a broken calibration file is kept aside and the estimator calibrates online"

echo "| service | malformed input | the one line it prints (exit 2) |"
echo "|---|---|---|"
printf '%s\n' "${rows[@]}"
echo "PASSED: ${#rows[@]} malformed inputs refused with exit 2 and one line naming the file"

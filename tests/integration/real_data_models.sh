#!/usr/bin/env bash
# The shipped real-data models (models/hugadb) in the services, end to end:
# both services start with them, and every answer to a walk streamed through
# the bridge equals the offline batch pipeline with those models. Then a
# classifier with another window than the estimator's (40 samples, trained
# here for one epoch): copy-configs writes each model's window into its
# service's features: section, the services run them and still answer as the
# batch pipeline does, each network with its own window; without that section the
# classifier refuses to start, naming the field and both values.
source "$(dirname "$0")/lib.sh" "$1" "$2" 85
GAIT_TRAIN=$BUILD_DIR/tools/gait-train/gait-train
MODELS=$SOURCE_DIR/models/hugadb

# stream_and_check ESTIMATOR CLASSIFIER: the walk through the services with
# these models; every answer as the batch pipeline's.
stream_and_check() {
  "$SOURCE_DIR/deploy/copy-configs.sh" "$WORK" "$DOMAIN_ID" --estimator-model "$1" --classifier-model "$2"
  start_services
  "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 --print-every-s 0 \
    --uplink-log "$WORK/uplink.csv" --downlink-log "$WORK/downlink.csv" > "$WORK/mcu-sim.log" 2>&1 ||
    fail "gait-mcu-sim failed"
  stop bridge
  stop estimator
  stop classifier
  # Models trained on people are less sure of a simulated walk than the
  # simulator's own (low-confidence answers go down invalid), as is a model
  # trained for one epoch: this checks that what they answer is right, not
  # how much of it is valid.
  local sent=$(($(wc -l < "$WORK/uplink.csv") - 1))
  "$CHECK_DOWNLINK" --uplink-log "$WORK/uplink.csv" --downlink-log "$WORK/downlink.csv" \
    --bridge-config "$WORK/sensor_bridge.yaml" --calibration "$WORK/calibration.yaml" \
    --estimator "$1" --classifier "$2" --min-valid $((sent / 4)) ||
    fail "the downlink differs from the offline pipeline with $(basename "$1") and $(basename "$2")"
}

make_walk NW:2,LW:6,SA:6,LW:4,SD:6,LW:4
stream_and_check "$MODELS/estimator.model" "$MODELS/classifier.model"
grep -q "model classifier-hugadb" "$WORK/classifier.log" || fail "the classifier did not load the real-data model"
echo "PASS: the real-data models answer through the services as the batch pipeline does"

printf 'model: classifier\noutput: %s\ntrain: [%s]\npatience: 0\nmax_epochs: 1\nwindow_length_samples: 40\n' \
  "$WORK/window40.model" "$WORK/walk.csv" > "$WORK/window40.yaml"
"$GAIT_TRAIN" "$WORK/window40.yaml" > "$WORK/train.log" 2>&1 || fail "gait-train: $(tail -2 "$WORK/train.log")"
stream_and_check "$MODELS/estimator.model" "$WORK/window40.model"
grep -q "^  window_length_samples: 40" "$WORK/classifier.yaml" || fail "copy-configs did not write the classifier's window"
# The estimator, too, refuses a model whose window its configuration does not
# state: that it answered at all shows copy-configs wrote whatever it needed.
estimator_window=$(grep -a -m1 '^  window_length_samples:' "$MODELS/estimator.model" | awk '{ print $2 }')
echo "PASS: a 40-sample classifier beside a $estimator_window-sample estimator answers as the batch pipeline does"

sed '/^features:/,$d' "$WORK/classifier.yaml" > "$WORK/classifier-without-window.yaml"
rc=0
timeout 20 "$CLASSIFIER" -c "$WORK/classifier-without-window.yaml" > "$WORK/refused.log" 2>&1 || rc=$?
[[ $rc -ne 0 && $rc -ne 124 ]] || fail "the classifier started (or hung) with a configuration of another window"
grep -q "window_length_samples = 40, but this configuration uses 60" "$WORK/refused.log" ||
  fail "the refusal does not name the window: $(cat "$WORK/refused.log")"
echo "PASS: without the window in its configuration the classifier refuses to start (exit $rc)"
echo "PASSED"

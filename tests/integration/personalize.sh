#!/usr/bin/env bash
# Personalisation as a clinic does it, on a simulated person the generic
# (simulator) models were not trained for: a slow, long-stanced gait, a
# sensor mounted high and turned, shallow stairs. (1) A calibration walk is
# recorded by the recorder (gait/imu, the foot force sensors on gait/contact,
# the mode button on gait/mode_label). (2) gait-personalize fine-tunes the
# estimator and the classifier on it. (3) The services are redeployed with
# the personal models (SIGHUP, no restart) and answer another walk of the
# same person, recorded; so did the generic ones before. The personal answers
# must score better (phase MAE and mode accuracy, steady gait). Walks without
# stairs or labels, and a too short one, are refused with the reason.
source "$(dirname "$0")/lib.sh" "$1" "$2" 77
RECORDER=$BUILD_DIR/services/recorder/recorder
REPLAY=$BUILD_DIR/tools/gait-replay/gait-replay
EXPORT=$BUILD_DIR/tools/gait-export/gait-export
EVAL=$BUILD_DIR/tools/gait-eval/gait-eval
PERSONALIZE=$BUILD_DIR/tools/gait-personalize/gait-personalize
QOS=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml
person=(--stride-s 1.34 --stance-fraction 0.66 --angle-scale 0.8 --sensor-height-m 0.26
  --misalignment-deg 12,-10,8 --slope-deg 22)

simulate() {  # NAME SEQUENCE SEED
  "$GAIT_SIM" --out "$WORK/$1.csv" --sequence "$2" --seed "$3" "${person[@]}" > /dev/null
}
# record NAME [READERS]: replays NAME.csv as fast as its readers acknowledge
# into the recordings folder NAME/ (the recorder, and any services started).
record() {
  local name=$1 readers=${2:-1}
  start "recorder_$name" "$RECORDER" -c "$WORK/recorder.yaml" -o "$WORK/$name"
  wait_for_log "recorder_$name" "recording to"
  "$REPLAY" "$WORK/$name.csv" --qos-file "$QOS" --domain "$DOMAIN_ID" --speed 0 --wait-readers "$readers" \
    --linger-s 1 > "$WORK/replay-$name.log" 2>&1 || fail "gait-replay of $name failed"
  stop "recorder_$name"
}

# (1) The calibration walk: under 1.5 minutes, level walking and both stairs twice.
simulate calibration_walk NW:2,LW:14,SA:12,LW:8,SD:12,LW:8,SA:10,LW:6,SD:10 21
record calibration_walk
"$EXPORT" "$WORK"/calibration_walk/*.mcap --summary > "$WORK/calibration-summary.txt"
grep -q "gait/mode_label" "$WORK/calibration-summary.txt" || fail "the calibration walk has no button presses"

# (2) Personalise.
"$PERSONALIZE" "$WORK"/calibration_walk/*.mcap --out "$WORK/personal" --base-models "$MODELS" \
  > "$WORK/personalize.log" 2>&1 || fail "gait-personalize failed: $(tail -n 3 "$WORK/personalize.log")"
sed -n '/^calibration walk/,$p' "$WORK/personalize.log"
grep -q "^estimator: personal" "$WORK/personalize.log" || fail "the estimator was not personalised"
grep -q "^classifier: personal" "$WORK/personalize.log" || fail "the classifier was not personalised"
cmp -s "$WORK/personal/personalize.txt" <(sed -n '/^calibration walk/,$p' "$WORK/personalize.log") ||
  fail "personalize.txt differs from what gait-personalize printed"

# (3) Another walk of the same person through the services, generic, then
# personal.
simulate test NW:2,LW:10,SA:10,LW:6,SD:10,LW:6 22
"$GAIT_CALIBRATE" "$WORK/test.csv" --model "$MODELS/estimator.model" --device-id right_shank \
  -o "$WORK/calibration.yaml" > /dev/null
without_force_sensors() {  # CSV → the same without the foot force columns
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
keep = [i for i, name in enumerate(rows[0]) if not name.endswith("_force")]
csv.writer(sys.stdout, lineterminator="\n").writerows([r[i] for i in keep] for r in rows)
PY
}
set_models() {  # ESTIMATOR_MODEL CLASSIFIER_MODEL: in the services' configuration files
  sed -i "s|^model: .*|model: $1|" "$WORK/estimator.yaml"
  sed -i "s|^model: .*|model: $2|" "$WORK/classifier.yaml"
}
answers() {  # NAME → "phase_mae_percent accuracy" of the running services' steady answers to the test walk
  without_force_sensors "$WORK/test.csv" > "$WORK/$1.csv"  # the services need only gait/imu
  cp "$WORK/test.yaml" "$WORK/$1.yaml"
  record "$1" 3
  "$EXPORT" "$WORK/$1"/*.mcap --estimates --out "$WORK/$1-answers.csv" > /dev/null || fail "gait-export of $1"
  "$EVAL" --recorded-estimates "$WORK/$1-answers.csv" "$WORK/test.csv" --json "$WORK/$1.json" > "$WORK/$1.txt" ||
    fail "gait-eval of $1"
  python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['columns'][0]['steady']; \
print(s['estimator']['phase_mae_percent'], s['classifier']['accuracy'])" "$WORK/$1.json"
}
set_models "$MODELS/estimator.model" "$MODELS/classifier.model"
start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml"
wait_for_log estimator "running:"
wait_for_log classifier "running:"
read -r generic_mae generic_accuracy < <(answers generic)

# Redeployed without a restart: SIGHUP reloads the configured model. A file
# the service cannot use is refused and the running model keeps answering.
set_models "$MODELS/classifier.model" "$MODELS/classifier.model"
kill -HUP "$PID_estimator"
wait_for_log estimator "SIGHUP: model not reloaded"
grep "SIGHUP" "$WORK/estimator.log"
set_models "$WORK/personal/estimator.model" "$WORK/personal/classifier.model"
kill -HUP "$PID_estimator" "$PID_classifier"
wait_for_log estimator "SIGHUP: model .*-personal answers from now on"
wait_for_log classifier "SIGHUP: model .*-personal answers from now on"
grep -h "answers from now on" "$WORK/estimator.log" "$WORK/classifier.log"
read -r personal_mae personal_accuracy < <(answers personal)
stop estimator
stop classifier
# A service that reloads nothing says so and runs on (stop: exit 0).
start recorder_hup "$RECORDER" -c "$WORK/recorder.yaml" -o "$WORK/hup"
wait_for_log recorder_hup "recording to"
kill -HUP "$PID_recorder_hup"
wait_for_log recorder_hup "SIGHUP ignored"
stop recorder_hup
printf 'another walk, steady gait: phase MAE generic %.2f %% -> personal %.2f %%; mode accuracy %.2f %% -> %.2f %%\n' \
  "$generic_mae" "$personal_mae" "$(awk -v a="$generic_accuracy" 'BEGIN { print 100 * a }')" \
  "$(awk -v a="$personal_accuracy" 'BEGIN { print 100 * a }')"
awk -v g="$generic_mae" -v p="$personal_mae" 'BEGIN { exit !(p < g) }' ||
  fail "the personal estimator is not better than the generic one on another walk"
awk -v g="$generic_accuracy" -v p="$personal_accuracy" 'BEGIN { exit !(p > g) }' ||
  fail "the personal classifier is not better than the generic one on another walk"
echo "PASS: the personal models answer another walk of the same person better than the generic ones"

# Walks that cannot personalise: refused, exit 2, the reason on one line.
expect_refusal() {  # TEXT NAME [OPTIONS...]
  local rc=0
  "$PERSONALIZE" "$WORK/$2"/*.mcap --out "$WORK/personal-$2" --base-models "$MODELS" "${@:3}" > /dev/null \
    2> "$WORK/refusal-$2.err" || rc=$?
  [[ $rc -eq 2 && $(wc -l < "$WORK/refusal-$2.err") -eq 1 ]] && grep -qF -- "$1" "$WORK/refusal-$2.err" ||
    fail "gait-personalize on $2 exited $rc with '$(cat "$WORK/refusal-$2.err")', expected 2 and '$1'"
  [[ ! -e "$WORK/personal-$2" ]] || fail "a refused walk wrote $WORK/personal-$2"
  echo "PASS: $(cat "$WORK/refusal-$2.err")"
}
simulate short NW:2,LW:14,SA:6,SD:6 23
record short
expect_refusal "s of labelled walking and stairs; at least 60 s are needed" short
expect_refusal "s of stair ascent; at least 10 s of each of level walking, stair ascent and stair descent" short \
  --min-walk-s 15
"$GAIT_SIM" --out "$WORK/unlabelled.csv" --sequence NW:2,LW:6 --seed 24 "${person[@]}" > /dev/null
python3 - "$WORK/unlabelled.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
i = rows[0].index("button")
for r in rows[1:]:
    r[i] = ""
csv.writer(open(sys.argv[1], "w", newline=""), lineterminator="\n").writerows(rows)
PY
record unlabelled
expect_refusal "no mode-button presses" unlabelled
echo "PASSED"

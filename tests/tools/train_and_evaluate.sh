#!/usr/bin/env bash
# End-to-end test of gait-train and gait-eval on simulated labelled recordings:
# all three networks train and evaluate; bad configurations, a missing
# recording and a corrupted model fail with a one-line message and the
# documented exit code; Ctrl-C saves the best model so far.
# Usage: train_and_evaluate.sh <tools-build-dir> <work-dir>
set -euo pipefail
tools=$1
work=$2
train="$tools/gait-train/gait-train"
evaluate="$tools/gait-eval/gait-eval"

rm -rf "$work"
mkdir -p "$work"
cd "$work"
for i in 1 2 3; do
  "$tools/gait-sim/gait-sim" --out "synthetic-$i.csv" --seed "$i" --subject "s$i" --stride-s "1.0$i" \
    --sequence "LW:10,SA:10,LW:10,SD:10,NW:3,LW:10" > /dev/null
done

fail() { echo "FAIL: $*"; exit 1; }

# expect_failure <exit code> <text the one-line error must contain> <command...>
expect_failure() {
  local code=$1 text=$2
  shift 2
  set +e
  "$@" > out.txt 2> err.txt
  local rc=$?
  set -e
  [ "$rc" -eq "$code" ] || fail "$* exited $rc, expected $code: $(cat err.txt)"
  grep -qF -- "$text" err.txt || fail "$* said '$(cat err.txt)', expected it to mention '$text'"
  [ "$(wc -l < err.txt)" -eq 1 ] || fail "$* printed more than one error line"
  echo "PASS: $(head -c 150 err.txt)"
}

for role in estimator classifier baseline; do
  cat > "$role.yaml" <<YAML
model: $role
output: $role.model
train: [synthetic-1.csv, synthetic-2.csv]
validation: [synthetic-3.csv]
max_epochs: 3
patience: 100
YAML
  "$train" "$role.yaml" > "$role.out"
  [ -s "$role.model" ] || fail "$role: no model written"
  [ "$(wc -l < "$role.model.train.csv")" -eq 4 ] || fail "$role: log should have a header and 3 epochs"
  grep -q "epoch    3" "$role.out" || fail "$role: no progress line for epoch 3"
  grep -q "kept epoch" "$role.model.train.svg" || fail "$role: no learning curve beside the log"
  echo "PASS: trained $role"
done

# The model names its training data relative to the configuration's folder,
# however the paths were given: here absolute paths in a file named from another folder.
mkdir -p configs/sub
printf 'model: baseline\noutput: %s\ntrain: [%s]\npatience: 0\nmax_epochs: 1\n' "$work/configs/sub/b.model" \
  "$work/synthetic-1.csv" > configs/sub/b.yaml
(cd configs && "$train" sub/b.yaml > /dev/null)
grep -a -m1 -A1 "^  data:" configs/sub/b.model | grep -qF -- "- ../../synthetic-1.csv" ||
  fail "the model does not name its training data relative to its configuration: $(grep -a -m1 -A1 "^  data:" configs/sub/b.model)"
echo "PASS: training data named relative to the configuration's folder"

"$train" --learning-curve estimator.model.train.csv --out curve.svg > curve.out
grep -q "wrote curve.svg (3 epochs, kept epoch" curve.out || fail "no learning curve from an existing log"
for label in ">training<" ">validation<" ">epoch<"; do
  grep -q "$label" curve.svg || fail "learning curve lacks '$label'"
done
expect_failure 2 "config: a training configuration is required" "$train"
echo "PASS: learning curves, after training and from a log"

# A fixed number of epochs (patience: 0) needs no validation set: the last epoch is kept.
printf 'model: estimator\noutput: fixed.model\ntrain: [synthetic-1.csv, synthetic-2.csv, synthetic-3.csv]\nmax_epochs: 2\npatience: 0\n' > fixed.yaml
"$train" fixed.yaml > fixed.out
grep -q "max_epochs reached after 2 epochs; kept the last epoch 2, validation loss nan" fixed.out ||
  fail "fixed epochs: $(tail -3 fixed.out)"
[ "$(tail -1 fixed.model.train.csv | cut -d, -f3)" = nan ] || fail "fixed epochs: the log's validation loss is not nan"
"$train" --learning-curve fixed.model.train.csv --out fixed-curve.svg > /dev/null
grep -q "no validation set: the model is the last epoch" fixed-curve.svg || fail "fixed epochs: curve title"
"$evaluate" --estimator fixed.model synthetic-3.csv > /dev/null || fail "fixed epochs: the model does not load"
printf 'model: estimator\noutput: x.model\ntrain: [synthetic-1.csv]\npatience: 0\n' > fixed-open.yaml
expect_failure 2 "fixed-open.yaml: max_epochs: required with patience: 0" "$train" fixed-open.yaml
printf 'model: estimator\noutput: x.model\ntrain: [synthetic-1.csv]\n' > no-validation.yaml
expect_failure 2 "no-validation.yaml: validation: missing (early stopping needs it" "$train" no-validation.yaml
echo "PASS: a fixed number of epochs without a validation set"

# Augmentation: an altered copy of each training device, named in the progress lines; never of validation.
printf 'model: baseline\noutput: augmented.model\ntrain: [synthetic-1.csv, synthetic-2.csv]\nvalidation: [synthetic-3.csv]\nmax_epochs: 1\naugmentation:\n  copies: 1\n  rotation_deg: 15\n  source_rates_hz: [40]\n  time_stretch_percent: 15\n' > augmented.yaml
"$train" augmented.yaml > augmented.out
[ "$(grep -c "^  augment .* copy 1: turned .*, stretched in time x[01][.][0-9]*, sampled at 40 Hz" augmented.out)" -ge 1 ] ||
  fail "augmentation: no alteration line"
grep -q "^  train      synthetic-1.csv as .*+copy1: " augmented.out || fail "augmentation: no windows of the copy"
! grep -q "^  validation .*+copy" augmented.out || fail "augmentation: the validation set was augmented"
for bad in "copies: 11" "rotation_deg: 50" "source_rates_hz: [5]" "time_stretch_percent: 40" "turns: 3"; do
  printf 'model: baseline\noutput: x.model\ntrain: [synthetic-1.csv]\nvalidation: [synthetic-3.csv]\naugmentation:\n  copies: 1\n  %s\n' "$bad" > bad-augmentation.yaml
  field=${bad%%:*}
  [ "$field" = copies ] && sed -i '/copies: 1$/d' bad-augmentation.yaml
  expect_failure 2 "bad-augmentation.yaml: augmentation.$field:" "$train" bad-augmentation.yaml
done
echo "PASS: augmented copies of the training devices, and bad augmentation settings named"

# Fine-tuning starts from a model of the same role and features, and only from one.
printf 'model: estimator\noutput: tuned.model\ninitial_model: estimator.model\ntrain: [synthetic-2.csv]\nvalidation: [synthetic-3.csv]\nmax_epochs: 1\n' > tune.yaml
"$train" tune.yaml > tune.out
grep -q "fine-tuning .*estimator.model" tune.out && [ -s tuned.model ] || fail "fine-tuning wrote no model"
sed 's/^model: estimator/model: classifier/' tune.yaml > tune-role.yaml
expect_failure 2 "estimator.model: initial_model: is of kind estimator, the configuration trains kind classifier" "$train" tune-role.yaml
printf 'model: classifier\noutput: t.model\ninitial_model: baseline.model\ntrain: [synthetic-2.csv]\nvalidation: [synthetic-3.csv]\n' > tune-window.yaml
expect_failure 2 "baseline.model: initial_model: its features (window 1 samples" "$train" tune-window.yaml
echo "PASS: fine-tuning from a model, and refused from the wrong one"

"$evaluate" --estimator estimator.model --classifier classifier.model --baseline baseline.model \
  --train synthetic-1.csv synthetic-2.csv --validation synthetic-3.csv --json scores.json synthetic-3.csv > eval.out
grep -q "Gait phase  300 ms  MAE in %" eval.out || fail "gait-eval printed no Table II"
grep -qE "^ +Train +Val +Test" eval.out || fail "gait-eval columns are not Train, Val, Test"
python3 -c "import json,sys; d=json.load(open('scores.json')); c=[x['name'] for x in d['columns']]; \
sys.exit(0 if c[:3]==['Train','Val','Test'] and d['columns'][2]['steady']['estimator']['phase_samples'] > 0 else 1)" ||
  fail "scores.json is not valid, or lacks the Train/Val/Test columns"
echo "PASS: evaluated all three models"
"$evaluate" --estimator estimator.model --classifier classifier.model --mode-smoothing-ms 100 \
  --slope-smoothing-ms 200 synthetic-3.csv > smoothed.out
grep -qE "^mode changes, classifier, Test \(probabilities averaged over 100 ms" smoothed.out &&
  grep -qE "^changes into stairs, estimator, Test \(slope averaged over 200 ms; 0: per sample\): [1-9]" smoothed.out ||
  fail "gait-eval does not time the changes with the outputs averaged as asked"
"$evaluate" --estimator estimator.model --normalization device --columns-by-subject synthetic-2.csv synthetic-3.csv \
  > device.out
grep -q "Gait phase  300 ms  MAE in %" device.out || fail "gait-eval --normalization device printed no Table II"

"$evaluate" --estimator estimator.model --classifier classifier.model --baseline baseline.model \
  --figure fig.svg --figure-from-s 2 --figure-to-s 12 synthetic-3.csv > fig.out
grep -q "wrote fig.svg" fig.out || fail "gait-eval --figure printed no summary"
for title in "gait phase (%)" "slope (°)" "mode probabilities" "locomotion mode" "no history" ">LW<" ">SD<" \
  "estimator .*, classifier .*, baseline " "time (s)"; do
  grep -q "$title" fig.svg || fail "figure lacks '$title'"
done
tail -1 fig.svg | grep -q "</svg>" || fail "figure incomplete"
expect_failure 2 "--figure-to-s must be after" "$evaluate" --estimator estimator.model --figure f.svg \
  --figure-from-s 5 --figure-to-s 1 synthetic-3.csv
expect_failure 1 "nowhere/f.svg" "$evaluate" --estimator estimator.model --figure nowhere/f.svg synthetic-3.csv
echo "PASS: gait-eval draws Figures 3/4 and names a bad figure request"

printf 'model: estimator\noutput: x.model\ntrain: [synthetic-1.csv]\nvalidation: [synthetic-3.csv]\nbatchsize: 12\n' > typo.yaml
expect_failure 2 "typo.yaml: batchsize: unknown field" "$train" typo.yaml
printf 'model: estimator\ntrain: [synthetic-1.csv]\nvalidation: [synthetic-3.csv]\n' > no-output.yaml
expect_failure 2 "no-output.yaml: output: missing" "$train" no-output.yaml
printf 'model: estimator\noutput: x.model\ntrain: [synthetic-1.csv]\nvalidation: [synthetic-3.csv]\nbatch_size: many\n' > type.yaml
expect_failure 2 "type.yaml: batch_size: has the wrong type" "$train" type.yaml
printf 'model: estimator\noutput: x.model\ntrain: [a.csv]\nvalidation: [b.csv]\nnormalization: subject\n' > scope.yaml
expect_failure 2 "scope.yaml: normalization: must be recording or device, got 'subject'" "$train" scope.yaml
printf 'model: classifier\noutput: x.model\ntrain: [a.csv]\nvalidation: [b.csv]\nbalance_modes: true\nweight_modes: true\n' > both.yaml
expect_failure 2 "both.yaml: weight_modes: cannot be combined with balance_modes" "$train" both.yaml
printf 'model: regressor\noutput: x.model\ntrain: [a.csv]\nvalidation: [b.csv]\n' > role.yaml
expect_failure 2 "role.yaml: model: must be estimator, classifier or baseline" "$train" role.yaml
printf 'model: estimator\noutput: x.model\ntrain: [absent.csv]\nvalidation: [synthetic-3.csv]\n' > missing-recording.yaml
expect_failure 1 "absent.csv: recording not found" "$train" missing-recording.yaml
expect_failure 2 "missing.yaml: cannot open configuration file" "$train" missing.yaml

cp estimator.model corrupted.model
printf '\x7f' | dd of=corrupted.model bs=1 seek=$(( $(stat -c %s corrupted.model) - 100 )) conv=notrunc status=none
expect_failure 2 "corrupted.model: weights.crc32: checksum mismatch" "$evaluate" --estimator corrupted.model synthetic-3.csv
expect_failure 2 "give at least one of" "$evaluate" synthetic-3.csv
expect_failure 2 "eval.out:1: not a training log" "$train" --learning-curve eval.out

# Ctrl-C after the second epoch: the best model so far is saved, exit code 130.
cat > long.yaml <<YAML
model: estimator
output: interrupted.model
train: [synthetic-1.csv, synthetic-2.csv]
validation: [synthetic-3.csv]
max_epochs: 100000
patience: 100000
YAML
"$train" long.yaml > long.out 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  grep -q "epoch    2" long.out && break
  sleep 0.1
done
grep -q "epoch    2" long.out || { kill "$pid"; fail "training never reached epoch 2"; }
kill -INT "$pid"
set +e
wait "$pid"
rc=$?
set -e
[ "$rc" -eq 130 ] || fail "interrupted gait-train exited $rc, expected 130"
grep -q "interrupted (Ctrl-C)" long.out || fail "no interruption message"
"$evaluate" --estimator interrupted.model synthetic-3.csv > /dev/null || fail "the interrupted model does not load"
echo "PASS: Ctrl-C saved the best model so far"
echo "train_and_evaluate: all checks passed"

#!/usr/bin/env bash
# gait-crossval end to end on four simulated subjects: every fold trains and
# scores, the table and the JSON hold every subject, pooled and mean ± sd; a
# second run is the same to the digit (seeded, one thread per fold) and,
# with --keep-existing-models, scores the saved fold models without training;
# bad requests are one line and exit code 2.
#   crossval.sh TOOLS_DIR WORK_DIR
set -euo pipefail
source "$(dirname "$0")/four_subjects.sh" "$1" "$2"
for role in estimator classifier baseline; do
  printf 'model: %s\nmax_epochs: 3\npatience: 100\nseed: 1\n' "$role" > "$role.yaml"
done
crossval=("$tools/gait-crossval/gait-crossval" --estimator-config estimator.yaml --classifier-config classifier.yaml
  --baseline-config baseline.yaml --jobs 2)

"${crossval[@]}" --out first s1.csv s2.csv s3.csv s4.csv > first.txt
for subject in s1 s2 s3 s4; do
  for role in estimator classifier baseline; do
    [ -s "first/fold-$subject/$role.model" ] || fail "no $role model for the fold of $subject"
  done
done
grep -qE "^left-out subject +s1 +s2 +s3 +s4 +pooled +mean +sd" first.txt || fail "no column per subject, pooled, mean, sd"
for row in "Gait phase  MAE in %" "  balanced accuracy in %" "  recall SD in %" "Loc. mode no history accuracy %" \
  "Transitions" "confusion, classifier, steady"; do
  grep -qF "$row" first.txt || fail "the report lacks '$row'"
done
python3 - first/crossval.json <<'PY' || fail "crossval.json is incomplete"
import json, sys
d = json.load(open(sys.argv[1]))
assert [f["subject"] for f in d["folds"]] == ["s1", "s2", "s3", "s4"]
for f in d["folds"]:
    assert f["subject"] not in f["validation_subjects"]["estimator"]
    assert f["steady"]["classifier"]["mode_samples"] > 0 and f["steady"]["estimator"]["phase_samples"] > 0
pooled = d["pooled"]["steady"]["classifier"]
assert pooled["mode_samples"] == sum(f["steady"]["classifier"]["mode_samples"] for f in d["folds"])
assert 0.5 < pooled["balanced_accuracy"] <= 1.0 and len(pooled["recall"]) == 3
assert any(r["row"] == "balanced accuracy in %" and r["model"] == "baseline" for r in d["over_folds"])
for role in ("estimator", "classifier", "baseline"):
    kept = sorted(f["kept_epoch"][role] for f in d["folds"])
    assert all(1 <= k <= 3 for k in kept), kept
    assert d["median_kept_epoch"][role] == (kept[1] + kept[2]) / 2
PY
grep -qE "^estimator( +[1-3]){4} median [1-3]\.[05]$" first.txt || fail "the report does not list the kept epochs"
echo "PASS: four folds trained and scored; table and JSON complete"

# Without validation subjects, each fold trains a fixed number of epochs on all the others.
printf 'model: baseline\nmax_epochs: 2\npatience: 0\nseed: 1\n' > baseline-fixed.yaml
"$tools/gait-crossval/gait-crossval" --baseline-config baseline-fixed.yaml --validation-subjects 0 --out fixed \
  s1.csv s2.csv s3.csv s4.csv > fixed.txt
python3 - fixed/crossval.json <<'PY' || fail "a fold without validation subjects"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["validation_subjects_per_fold"] == 0
for f in d["folds"]:
    assert f["validation_subjects"]["baseline"] == [] and f["kept_epoch"]["baseline"] == 2
    assert f["steady"]["baseline"]["mode_samples"] > 0
assert d["median_kept_epoch"] == {"estimator": None, "classifier": None, "baseline": 2.0}
PY
grep -q "Epoch kept (the last of a fixed number, no validation)" fixed.txt || fail "the report does not say the epochs were fixed"
echo "PASS: --validation-subjects 0 trains on every other subject for a fixed number of epochs"

"${crossval[@]}" --out second s1.csv s2.csv s3.csv s4.csv > second.txt
diff <(sed -n '/^left-out/,/^wrote/p' first.txt | grep -v "^wrote") \
  <(sed -n '/^left-out/,/^wrote/p' second.txt | grep -v "^wrote") || fail "a second run gave other scores"
"${crossval[@]}" --out first --keep-existing-models s1.csv s2.csv s3.csv s4.csv > kept.txt
[ "$(grep -c "kept from an earlier run" kept.txt)" -eq 12 ] || fail "--keep-existing-models trained again"
diff <(sed -n '/^left-out/,/^wrote/p' first.txt) <(sed -n '/^left-out/,/^wrote/p' kept.txt) ||
  fail "the kept models score differently"
echo "PASS: reproducible, and resumable from the saved fold models"

"${crossval[@]}" --out first --keep-existing-models --mode-smoothing-ms 100 --json smoothed.json \
  s1.csv s2.csv s3.csv s4.csv > smoothed.txt
grep -q "mode probabilities averaged over 100 ms" smoothed.txt || fail "the report does not say the probabilities were averaged"
python3 - first/crossval.json smoothed.json <<'PY' || fail "mode changes are not timed, or smoothing changed nothing"
import json, sys
per_sample, smoothed = (json.load(open(p)) for p in sys.argv[1:])
assert per_sample["mode_smoothing_ms"] == 0 and smoothed["mode_smoothing_ms"] == 100
for d in (per_sample, smoothed):
    c = d["pooled"]["transitions"]["classifier"]
    # every walk: LW->SA, SA->LW, LW->SD, SD->LW
    assert c["mode_changes"] == 16, c["mode_changes"]
    assert c["mode_changes_missed"] < 16 and c["mode_change_delay_median_ms"] is not None
# the estimator is not averaged; the classifier's answers are
assert per_sample["pooled"]["steady"]["estimator"] == smoothed["pooled"]["steady"]["estimator"]
assert per_sample["pooled"]["steady"]["classifier"]["confusion"] != smoothed["pooled"]["steady"]["classifier"]["confusion"]
PY
echo "PASS: mode changes timed; probabilities averaged over 100 ms on request"

"${crossval[@]}" --out first --keep-existing-models --slope-smoothing-ms 200 --json slope.json \
  s1.csv s2.csv s3.csv s4.csv > slope.txt
grep -q "slope averaged over 200 ms" slope.txt || fail "the report does not say the slope was averaged"
python3 - first/crossval.json slope.json <<'PY' || fail "the slope's changes are not timed, or smoothing averaged the wrong outputs"
import json, sys
per_sample, smoothed = (json.load(open(p)) for p in sys.argv[1:])
assert per_sample["slope_smoothing_ms"] == 0 and smoothed["slope_smoothing_ms"] == 200
for d in (per_sample, smoothed):
    e = d["pooled"]["transitions"]["estimator"]
    # every walk: LW->SA and LW->SD, timed until the slope takes the stairs' sign
    assert e["mode_changes"] == 8, e["mode_changes"]
    assert e["mode_change_delay_median_ms"] is not None
before, after = per_sample["pooled"]["steady"]["estimator"], smoothed["pooled"]["steady"]["estimator"]
assert before["phase_mae_percent"] == after["phase_mae_percent"]  # the phase is never averaged
assert before["slope_mae_deg"] != after["slope_mae_deg"]
assert per_sample["pooled"]["steady"]["classifier"] == smoothed["pooled"]["steady"]["classifier"]
PY
echo "PASS: the estimator's slope averaged over 200 ms on request, its phase and the modes untouched"

# Robustness: the same fold models on the left-out subjects with the sensor turned and sampled slower, or walking slower.
"${crossval[@]}" --out first --keep-existing-models --test-rotation proximal:10 --test-source-rate-hz 40 \
  --json robust.json s1.csv s2.csv s3.csv s4.csv > robust.txt
grep -q "test recordings turned 10° about proximal, sampled at 40 Hz" robust.txt || fail "the report does not name the test conditions"
grep -q '"test_conditions": "turned 10° about proximal, sampled at 40 Hz"' robust.json || fail "the JSON does not name them"
"${crossval[@]}" --out first --keep-existing-models --test-time-stretch 1.15 s1.csv s2.csv s3.csv s4.csv > slower.txt
grep -q "test recordings stretched in time x1.15" slower.txt || fail "the report does not name the stretch"
cmp -s <(sed -n '/^left-out/,/^wrote/p' slower.txt | grep -v "^wrote") \
  <(sed -n '/^left-out/,/^wrote/p' first.txt | grep -v "^wrote") &&
  fail "a walk 15 % slower scored exactly as the recorded one"
echo "PASS: scored under other test conditions without training again"

# Ensembles: a model averaged with itself scores as itself; with another seed's it scores otherwise.
"${crossval[@]}" --out first --keep-existing-models --ensemble-with first --json self.json \
  s1.csv s2.csv s3.csv s4.csv > self.txt
grep -q "each network the mean of 2 models" self.txt || fail "the report does not say the networks were averaged"
diff <(sed -n '/^left-out/,/^wrote/p' first.txt | grep -v "^wrote") \
  <(sed -n '/^left-out/,/^wrote/p' self.txt | grep -v "^wrote") || fail "a model averaged with itself scored otherwise"
for role in estimator classifier baseline; do
  sed 's/^seed: 1$/seed: 2/' "$role.yaml" > "$role-seed2.yaml"
done
"$tools/gait-crossval/gait-crossval" --estimator-config estimator-seed2.yaml --classifier-config classifier-seed2.yaml \
  --baseline-config baseline-seed2.yaml --jobs 2 --out seed2 s1.csv s2.csv s3.csv s4.csv > seed2.txt
"${crossval[@]}" --out first --keep-existing-models --ensemble-with seed2 --json pair.json \
  s1.csv s2.csv s3.csv s4.csv > pair.txt
python3 - first/crossval.json seed2/crossval.json pair.json <<'PY' || fail "the ensemble of two seeds"
import json, sys
one, two, pair = (json.load(open(p)) for p in sys.argv[1:])
assert one["ensemble_members"] == 1 and pair["ensemble_members"] == 2
steady = lambda d, role: d["pooled"]["steady"][role]
assert steady(one, "estimator")["phase_mae_percent"] != steady(two, "estimator")["phase_mae_percent"]
for role in ("estimator", "classifier"):
    assert steady(pair, role) not in (steady(one, role), steady(two, role)), role
PY
echo "PASS: each network scored as the mean of two fold models on request"

# The modes decided with the slope too: reported beside the classifier's own, which stay as they were.
"${crossval[@]}" --out first --keep-existing-models --mode-with-slope --json fused.json \
  s1.csv s2.csv s3.csv s4.csv > fused.txt
[ "$(grep -c "^Mode with the slope, accuracy %" fused.txt)" -eq 2 ] || fail "no steady and transition rows of the fused modes"
grep -q "confusion, mode with the slope, steady" fused.txt || fail "no confusion matrix of the fused modes"
grep -q "^Mode with the slope" first.txt && fail "the fused rows appear without --mode-with-slope"
python3 - self.json fused.json <<'PY' || fail "the fused modes' JSON"
import json, sys
alone, fused = (json.load(open(p)) for p in sys.argv[1:])  # self.json: the fold models as they are
assert "classifier_with_slope" not in alone["pooled"]
assert alone["pooled"]["steady"]["classifier"] == fused["pooled"]["steady"]["classifier"]
both = fused["pooled"]["classifier_with_slope"]
assert both["steady"]["mode_samples"] == sum(f["classifier_with_slope"]["steady"]["mode_samples"] for f in fused["folds"])
# every classifier answer after the estimator's first is scored; the estimator's window is the shorter here
assert both["steady"]["mode_samples"] == fused["pooled"]["steady"]["classifier"]["mode_samples"]
assert 0.5 < both["steady"]["accuracy"] <= 1.0
assert any(r["model"] == "classifier_with_slope" and r["row"] == "balanced accuracy in %" for r in fused["over_folds"])
PY
echo "PASS: the modes decided with the slope are scored beside the classifier's"

expect_exit2() {  # TEXT COMMAND...
  local text=$1
  shift
  local rc=0
  "$@" > bad.out 2> bad.err || rc=$?
  [ "$rc" -eq 2 ] && [ "$(wc -l < bad.err)" -eq 1 ] && grep -qF -- "$text" bad.err ||
    fail "$* exited $rc with '$(cat bad.err)', expected 2 and '$text'"
  echo "PASS: $(cat bad.err)"
}
expect_exit2 "at least 3 subjects" "${crossval[@]}" --out x s1.csv s2.csv
printf 'model: estimator\ntrain: [s1.csv]\n' > with-train.yaml
expect_exit2 "with-train.yaml: train: the cross-validation chooses it for each fold" \
  "$tools/gait-crossval/gait-crossval" --estimator-config with-train.yaml --out x s1.csv s2.csv s3.csv
expect_exit2 "classifier.yaml: model: --estimator-config needs model: estimator" \
  "$tools/gait-crossval/gait-crossval" --estimator-config classifier.yaml --out x s1.csv s2.csv s3.csv
expect_exit2 "--test-rotation: 'up:10' is not AXIS:DEGREES" "${crossval[@]}" --out x --test-rotation up:10 \
  s1.csv s2.csv s3.csv
expect_exit2 "baseline.yaml: patience: --validation-subjects 0 leaves no validation set" \
  "$tools/gait-crossval/gait-crossval" --baseline-config baseline.yaml --validation-subjects 0 --out x s1.csv s2.csv s3.csv
expect_exit2 "nowhere/fold-s1/estimator.model: no such model (--ensemble-with" "${crossval[@]}" --out first \
  --keep-existing-models --ensemble-with nowhere s1.csv s2.csv s3.csv s4.csv
printf 'model: baseline\nmax_epochs: 1\npatience: 100\nseed: 1\nwindow_length_samples: 2\n' > baseline-window2.yaml
"$tools/gait-crossval/gait-crossval" --baseline-config baseline-window2.yaml --out window2 \
  s1.csv s2.csv s3.csv s4.csv > window2.txt
expect_exit2 "window2/fold-s1/baseline.model: features (window, sample rate, filters) differ from baseline.yaml's" \
  "$tools/gait-crossval/gait-crossval" --baseline-config baseline.yaml --out first --keep-existing-models \
  --ensemble-with window2 s1.csv s2.csv s3.csv s4.csv
expect_exit2 "--mode-with-slope needs both --estimator-config and --classifier-config" \
  "$tools/gait-crossval/gait-crossval" --classifier-config classifier.yaml --mode-with-slope --out x s1.csv s2.csv s3.csv
expect_exit2 "give at least one of" "$tools/gait-crossval/gait-crossval" --out x s1.csv s2.csv s3.csv
echo "crossval: all checks passed"

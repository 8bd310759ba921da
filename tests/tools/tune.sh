#!/usr/bin/env bash
# gait-tune end to end on four simulated subjects: the base configuration is
# trial 0 and is scored on every fold, every trial on the first rung's folds,
# the best written as a gait-train file that trains; the search is seeded (a
# second run is the same), goes on from its state when extended or
# interrupted, and bad requests are one line and exit code 2.
#   tune.sh TOOLS_DIR WORK_DIR
set -euo pipefail
source "$(dirname "$0")/four_subjects.sh" "$1" "$2"
printf 'model: classifier\nmax_epochs: 2\npatience: 0\nseed: 1\n' > classifier.yaml
cat > space.yaml <<'YAML'
only: [window_length_samples, hidden_units, hidden_activation, learning_rate, max_epochs]
window_length_samples: {low: 20, high: 60}
hidden_units: {low: 8, high: 32, log: true}
max_epochs: {low: 1, high: 3}
YAML
tune=("$tools/gait-tune/gait-tune" --config classifier.yaml --space space.yaml --first-rung-folds 2 --reduction 2
  --startup-trials 3 --jobs 2)
# The state without the timings, which differ from run to run.
state_without_times() { grep -v training_seconds "$1/tune-state.yaml"; }

"${tune[@]}" --out first --trials 6 s1.csv s2.csv s3.csv s4.csv > first.txt
grep -qE "^trial +0 \(base\) +2 folds +[0-9.]+ +4 folds +[0-9.]+ .* window_length_samples=60 hidden_units=128 \
hidden_activation=tanh learning_rate=0.001 max_epochs=2$" first.txt ||
  fail "trial 0 is not the base configuration scored on every fold"
[ "$(grep -cE '^trial +[0-9]+ .* 2 folds +[0-9.]+ ' first.txt)" -eq 6 ] || fail "not every trial was scored on 2 folds"
grep -qE "^best: trial [0-9]+, balanced-accuracy [0-9.]+ over all 4 folds" first.txt || fail "no best trial"
[ -s first/best-classifier.crossval.yaml ] || fail "no best-classifier.crossval.yaml"
grep -q "^output: classifier.model" first/best-classifier.yaml || fail "best-classifier.yaml names no output"
for s in s1 s2 s3 s4; do
  grep -q "$work/$s.csv" first/best-classifier.yaml || fail "best-classifier.yaml does not train on $s"
done
(cd first && "$tools/gait-train/gait-train" best-classifier.yaml > train.txt) || fail "gait-train refused the best YAML"
[ -s first/classifier.model ] || fail "gait-train made no model from the best YAML"
"$tools/gait-crossval/gait-crossval" --classifier-config first/best-classifier.crossval.yaml --validation-subjects 0 \
  --out crossval s1.csv s2.csv s3.csv s4.csv > crossval.txt || fail "gait-crossval refused the best YAML"
echo "PASS: six trials, the base on every fold, the best as gait-train and gait-crossval files"

"${tune[@]}" --out second --trials 6 s1.csv s2.csv s3.csv s4.csv > second.txt
diff <(state_without_times first) <(state_without_times second) > /dev/null || fail "the same seed gave another search"
echo "PASS: the same seed gives the same trials and scores"

"${tune[@]}" --out extended --trials 4 s1.csv s2.csv s3.csv s4.csv > extended-4.txt
"${tune[@]}" --out extended --trials 6 s1.csv s2.csv s3.csv s4.csv > extended-6.txt
grep -q "resuming .*: 4 trials" extended-6.txt || fail "the extended search did not resume"
if grep -qE "^trial [0-3]: fold s[13] scored" extended-6.txt; then
  fail "the extended search trained a first-rung fold of the first four trials again"
fi
diff <(state_without_times first) <(state_without_times extended) > /dev/null ||
  fail "extending a search from 4 to 6 trials gave other trials than 6 at once"
echo "PASS: an extended search goes on from its state to the same trials"

"${tune[@]}" --out interrupted --trials 6 s1.csv s2.csv s3.csv s4.csv > interrupted.txt 2> interrupted.err &
pid=$!
for _ in $(seq 1 400); do
  grep -q "scored" interrupted.txt 2> /dev/null && break
  sleep 0.02
done
kill -INT "$pid" 2> /dev/null || true
rc=0
wait "$pid" || rc=$?
if [ "$rc" -eq 130 ]; then
  grep -q "interrupted; .*tune-state.yaml holds every finished fold" interrupted.err || fail "no word on how to go on"
  "${tune[@]}" --out interrupted --trials 6 s1.csv s2.csv s3.csv s4.csv > resumed.txt
  grep -q "resuming" resumed.txt || fail "the interrupted search did not resume"
  diff <(state_without_times first) <(state_without_times interrupted) > /dev/null ||
    fail "an interrupted and resumed search differs from one run straight through"
  echo "PASS: an interrupted search exits 130 and, run again, ends as one run straight through"
else
  [ "$rc" -eq 0 ] || fail "the interrupted search exited $rc"
  echo "PASS (not exercised): the search finished before the interrupt reached it"
fi

# --max-weights: no trial's network is bigger (the report lists each one's weights).
printf 'model: classifier\nmax_epochs: 1\npatience: 0\nseed: 1\nwindow_length_samples: 20\nhidden_units: 16\n' \
  > small.yaml
"$tools/gait-tune/gait-tune" --config small.yaml --space space.yaml --first-rung-folds 2 --startup-trials 2 --jobs 2 \
  --max-weights 4000 --out small --trials 6 s1.csv s2.csv s3.csv s4.csv > small.txt
[ "$(grep -cE '^trial +[0-9]+ ' small.txt)" -eq 6 ] || fail "the small search did not make 6 trials"
awk '/^trial +[0-9]+ / { for (i = 1; i < NF; ++i) if ($(i + 1) == "weights" && $i > 4000) bad = 1 } END { exit bad }' \
  small.txt || fail "a trial's network has more than --max-weights 4000"
echo "PASS: --max-weights bounds every trial's network"

# The estimator, searched for the slope's sign.
printf 'model: estimator\nmax_epochs: 1\npatience: 0\nseed: 1\n' > estimator.yaml
"$tools/gait-tune/gait-tune" --config estimator.yaml --space space.yaml --first-rung-folds 2 --startup-trials 2 \
  --jobs 2 --objective slope-sign --out estimator --trials 3 s1.csv s2.csv s3.csv s4.csv > estimator.txt
grep -qE "^best: trial [0-9]+, slope-sign [0-9.]+ over all 4 folds" estimator.txt || fail "no best estimator"
[ -s estimator/best-estimator.yaml ] || fail "no best-estimator.yaml"
echo "PASS: an estimator search by the slope's sign"

# Bounded by the phase MAE: every trial's is reported against the base's, and
# the best is within the bound.
"$tools/gait-tune/gait-tune" --config estimator.yaml --space space.yaml --first-rung-folds 2 --startup-trials 2 \
  --jobs 2 --objective slope-sign --max-phase-mae-rise 0.5 --out bounded --trials 4 s1.csv s2.csv s3.csv s4.csv \
  > bounded.txt
[ "$(grep -cE '^trial +[0-9]+ .* phase MAE [0-9.]+ % \([+-][0-9.]+' bounded.txt)" -eq 4 ] ||
  fail "the bounded search does not report each trial's phase MAE against the base's"
grep -qE '^trial +0 \(base\) .* phase MAE [0-9.]+ % \(\+0\.00\)$' bounded.txt || fail "the base is not its own reference"
best_line=$(grep -E "^best: trial [0-9]+, slope-sign [0-9.]+ over all 4 folds  phase MAE" bounded.txt) ||
  fail "no bounded best estimator"
rise=$(sed -E 's/.*phase MAE [0-9.]+ % \(([+-][0-9.]+).*/\1/' <<< "$best_line")
awk -v r="$rise" 'BEGIN { exit !(r <= 0.5) }' || fail "the best trial's phase MAE rose $rise, past the bound 0.5"
if grep -q "past the bound" <<< "$best_line"; then fail "the best trial is past the bound"; fi
echo "PASS: a search by the slope's sign bounded by the phase MAE ($best_line)"

expect_refusal() {  # NAME TEXT gait-tune options...: exit 2 and a one-line message with TEXT
  local name=$1 text=$2
  shift 2
  local rc=0
  "$tools/gait-tune/gait-tune" "$@" > "$name.out" 2> "$name.err" || rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2"
  [ "$(wc -l < "$name.err")" -eq 1 ] || fail "$name: not one line: $(cat "$name.err")"
  grep -qF -- "$text" "$name.err" || fail "$name: '$(cat "$name.err")' does not say '$text'"
}
printf 'model: classifier\nmax_epochs: 2\npatience: 3\n' > early.yaml
expect_refusal early-stopping "early.yaml: patience" --config early.yaml --out bad s1.csv s2.csv s3.csv s4.csv
printf 'window_length_samples: {low: 0, high: 10}\n' > bad-space.yaml
expect_refusal bad-range "window_length_samples" --config classifier.yaml --space bad-space.yaml --out bad-range \
  s1.csv s2.csv s3.csv s4.csv
expect_refusal other-search "description: seed differs" "${tune[@]:1}" --out first --trials 6 --seed 2 \
  s1.csv s2.csv s3.csv s4.csv
expect_refusal two-subjects "at least 3 subjects" --config classifier.yaml --out few s1.csv s2.csv
expect_refusal objective "does not score a classifier" --config classifier.yaml --objective phase-mae --out obj \
  s1.csv s2.csv s3.csv s4.csv
expect_refusal phase-bound "this search's objective is balanced-accuracy" --config classifier.yaml \
  --max-phase-mae-rise 0.1 --out bound s1.csv s2.csv s3.csv s4.csv
expect_refusal too-big "more than --max-weights 1000" --config small.yaml --max-weights 1000 --out big \
  s1.csv s2.csv s3.csv s4.csv
echo "PASS: bad requests are one line and exit code 2"

#!/usr/bin/env bash
# The shipped cross-validation protocol (models/crossval-hugadb.sh: every
# fold trains the estimator and the classifier on the seven other subjects
# for the fixed epochs of models/lib/hugadb_training.sh) with another
# augmentation: section in both configurations instead of the shipped one
# (docs/training.md#augmentation; AUGMENTATION none trains on the recordings
# alone), then the same fold models scored under the test conditions of
# models/hugadb/robustness.txt. The report goes to
# models/hugadb/crossval-augmentation-NAME.txt. Each augmented copy adds the
# whole training set again: with one copy a fold's estimator trains about
# twice as long, and the whole run takes about 12 min on 2 cores (7 min with none).
# Usage: models/crossval-hugadb-augmented.sh NAME AUGMENTATION|none [hugadb-dir=../shared/data/hugadb]
#                                            [build-dir=build/release] [work-dir=build/hugadb-augmented-NAME]
#   e.g. models/crossval-hugadb-augmented.sh rotation '{copies: 1, rotation_deg: 15}'
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
name=${1:?usage: models/crossval-hugadb-augmented.sh NAME AUGMENTATION [hugadb-dir] [build-dir] [work-dir]}
augmentation=${2:?usage: models/crossval-hugadb-augmented.sh NAME AUGMENTATION [hugadb-dir] [build-dir] [work-dir]}
hugadb=${3:-../shared/data/hugadb}
build=${4:-build/release}
work=${5:-build/hugadb-augmented-$name}
source "$root/models/lib/hugadb_training.sh"
hugadb_crossval_import crossval-hugadb-augmented "$hugadb" "$build/tools" "$work"
tools=$(cd "$build/tools" && pwd)
work=$(cd "$work" && pwd)
for role in estimator classifier; do
  {
    hugadb_crossval_config "$role" "$role-hugadb" fixed | grep -v '^augmentation:'
    [[ $augmentation == none ]] || echo "augmentation: $augmentation"
  } > "$work/$role.yaml"
done
crossval=("$tools/gait-crossval/gait-crossval" --estimator-config "$work/estimator.yaml"
  --classifier-config "$work/classifier.yaml" --out "$work/folds" --validation-subjects 0)
report=$root/models/hugadb/crossval-augmentation-$name.txt
changed="with 'augmentation: $augmentation' instead of the shipped one"
[[ $augmentation != none ]] || changed="without augmentation"
{
  echo "# The shipped protocol $changed in the estimator's and the classifier's"
  echo "# configurations (models/crossval-hugadb-augmented.sh $name '$augmentation'), then the same fold"
  echo "# models under the test conditions of robustness.txt."
  echo
  "${crossval[@]}" --json "$work/crossval.json" "$work"/recordings/*.csv | sed -e "s|$work/|work-dir/|g"
  for condition in "${HUGADB_ROBUSTNESS_CONDITIONS[@]}"; do
    echo
    # shellcheck disable=SC2086
    "${crossval[@]}" --keep-existing-models $condition --json "$work/robustness.json" "$work"/recordings/*.csv |
      sed -n '/^Leave-one-subject-out/,/^samples (classifier)/p'
  done
} > "$report"
echo "crossval-hugadb-augmented: wrote ${report#"$root"/}"

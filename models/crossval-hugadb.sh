#!/usr/bin/env bash
# Leave-one-subject-out cross-validation of the real-data settings over every
# HuGaDB subject the importer keeps: imports HuGaDB and runs gait-crossval on
# the estimator, the classifier and the no-history baseline with the settings
# of models/train-hugadb-models.sh. Each fold trains on all seven other
# subjects for the fixed number of epochs of models/lib/hugadb_training.sh;
# the table goes to models/hugadb/crossval.txt (.json). The same fold models
# then score the left-out subjects with the sensor turned 10° about each axis
# and 20° about two, sampled at 40 Hz, and walking 15 % faster and slower
# (models/hugadb/robustness.txt), and
# with the mode probabilities averaged over 50-300 ms
# (models/hugadb/crossval-mode-smoothing.txt), and with the modes decided by
# the classifier and the estimator's slope together
# (models/hugadb/crossval-mode-with-slope.txt).
# About 22 min on 2 cores, and up to 22 GB of memory with two folds at a time (--jobs 1: one).
#
# --early-stopping instead holds the next subject of each fold back for early
# stopping, as the epoch counts were chosen: its report lists the epoch each
# fold kept (models/hugadb/crossval-early-stopping.txt, .json; about 30 min).
# Usage: models/crossval-hugadb.sh [hugadb-dir=../shared/data/hugadb] [build-dir=build/release]
#                                  [work-dir=build/hugadb-crossval] [--early-stopping] [extra gait-crossval options...]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
hugadb=${1:-../shared/data/hugadb}
build=${2:-build/release}
work=${3:-build/hugadb-crossval}
shift $(($# < 3 ? $# : 3))
early_stopping=false
if [[ ${1:-} == --early-stopping ]]; then
  early_stopping=true
  shift
fi
source "$root/models/lib/hugadb_training.sh"
hugadb_crossval_import crossval-hugadb "$hugadb" "$build/tools" "$work"
tools=$(cd "$build/tools" && pwd)
mkdir -p "$root/models/hugadb"
work=$(cd "$work" && pwd)
out=$root/models/hugadb

for role in estimator classifier baseline; do
  if $early_stopping; then
    hugadb_crossval_config "$role" "$role-hugadb" > "$work/$role.yaml"
  else
    hugadb_crossval_config "$role" "$role-hugadb" fixed > "$work/$role.yaml"
  fi
done
crossval=("$tools/gait-crossval/gait-crossval" --estimator-config "$work/estimator.yaml"
  --classifier-config "$work/classifier.yaml" --baseline-config "$work/baseline.yaml" --out "$work/folds")
if $early_stopping; then
  crossval+=(--validation-subjects 1 "$@")
  "${crossval[@]}" --json "$out/crossval-early-stopping.json" "$work"/recordings/*.csv |
    sed -e "s|$work/|work-dir/|g" -e "s|$root/||g" | tee "$out/crossval-early-stopping.txt"
  exit 0
fi
crossval+=(--validation-subjects 0 "$@")
"${crossval[@]}" --json "$out/crossval.json" "$work"/recordings/*.csv |
  sed -e "s|$work/|work-dir/|g" -e "s|$root/||g" | tee "$out/crossval.txt"

: > "$out/robustness.txt"
for condition in "${HUGADB_ROBUSTNESS_CONDITIONS[@]}"; do
  # shellcheck disable=SC2086
  "${crossval[@]}" --keep-existing-models $condition --json "$work/robustness.json" "$work"/recordings/*.csv |
    sed -n '/^Leave-one-subject-out/,/^samples (classifier)/p' >> "$out/robustness.txt"
  echo >> "$out/robustness.txt"
done

{
  echo "# The classifiers' probabilities averaged over 50, 100, 200 and 300 ms, scored with the fold models of"
  echo "# crossval.txt (gait-crossval --keep-existing-models --mode-smoothing-ms MS)."
  for ms in 50 100 200 300; do
    echo
    echo "## --mode-smoothing-ms $ms"
    "${crossval[@]}" --keep-existing-models --mode-smoothing-ms "$ms" --json "$work/smoothing.json" \
      "$work"/recordings/*.csv | sed -n '/^Leave-one-subject-out/,/^changes (classifier)/p'
  done
} > "$out/crossval-mode-smoothing.txt"

{
  echo "# The modes decided by the classifier and the estimator's slope together, scored with the fold models of"
  echo "# crossval.txt (gait-crossval --keep-existing-models --mode-with-slope)."
  echo
  "${crossval[@]}" --keep-existing-models --mode-with-slope --json "$work/mode-with-slope.json" \
    "$work"/recordings/*.csv | sed -n '/^Leave-one-subject-out/,/^Epoch kept/p' | sed '$d'
} > "$out/crossval-mode-with-slope.txt"

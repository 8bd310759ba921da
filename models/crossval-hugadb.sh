#!/usr/bin/env bash
# Leave-one-subject-out cross-validation of the real-data settings over every
# HuGaDB subject the importer keeps: imports HuGaDB, runs gait-crossval (the
# estimator, the classifier and the no-history baseline with the settings of
# models/train-hugadb-models.sh, early stopping on the next subject), writes
# the table to models/hugadb/crossval.txt (.json), then scores the same fold
# models with the sensor turned 10° about each axis and sampled at 40 Hz
# (models/hugadb/robustness.txt). About 17 min on 2 cores.
# Usage: models/crossval-hugadb.sh [hugadb-dir=../shared/data/hugadb] [build-dir=build/release]
#                                  [work-dir=build/hugadb-crossval] [extra gait-crossval options...]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
hugadb=${1:-../shared/data/hugadb}
build=${2:-build/release}
work=${3:-build/hugadb-crossval}
shift $(($# < 3 ? $# : 3))
if [[ ! -d "$hugadb/Data" ]]; then
  echo "crossval-hugadb: $hugadb/Data not found (HuGaDB is not part of the repository)" >&2
  exit 2
fi
tools=$(cd "$build/tools" && pwd)
mkdir -p "$work" "$root/models/hugadb"
work=$(cd "$work" && pwd)
"$tools/gait-import/gait-import" --hugadb "$hugadb" --out "$work/recordings" --min-level-walking-s 0 > "$work/import.txt"

source "$root/models/lib/hugadb_training.sh"
for role in estimator classifier baseline; do
  hugadb_crossval_config "$role" "$role-hugadb" > "$work/$role.yaml"
done
crossval=("$tools/gait-crossval/gait-crossval" --estimator-config "$work/estimator.yaml"
  --classifier-config "$work/classifier.yaml" --baseline-config "$work/baseline.yaml" --out "$work/folds" "$@")
"${crossval[@]}" --json "$root/models/hugadb/crossval.json" "$work"/recordings/*.csv |
  sed -e "s|$work/|work-dir/|g" -e "s|$root/||g" | tee "$root/models/hugadb/crossval.txt"

: > "$root/models/hugadb/robustness.txt"
for condition in "--test-rotation anterior:10" "--test-rotation proximal:10" "--test-rotation right:10" \
  "--test-source-rate-hz 40"; do
  # shellcheck disable=SC2086
  "${crossval[@]}" --keep-existing-models $condition --json "$work/robustness.json" "$work"/recordings/*.csv |
    sed -n '/^Leave-one-subject-out/,/^samples (classifier)/p' >> "$root/models/hugadb/robustness.txt"
  echo >> "$root/models/hugadb/robustness.txt"
done

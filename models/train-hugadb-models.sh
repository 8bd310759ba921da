#!/usr/bin/env bash
# Reproduces the real-data models in models/hugadb/ from HuGaDB: imports it
# with gait-import (200 Hz, foot-IMU phase labels, corrupted/saturated
# channels excluded), trains the estimator, the classifier and the no-history
# baseline on subjects 1, 2, 3, 5, 6 (validation: subject 7), and writes their
# Table II on the held-out subjects 8 and 9 to models/hugadb/table2.txt, and
# the simulator-trained models' Table II on the same subjects to
# models/hugadb/sim-models-on-hugadb.txt.
# Usage: models/train-hugadb-models.sh [hugadb-dir=../shared/data/hugadb] [build-dir=build/release]
#                                      [work-dir=build/hugadb-models]
set -euo pipefail
shopt -s nullglob  # a subject may have no usable file of one activity
cd "$(dirname "$0")/.."
root=$(pwd)
hugadb=${1:-../shared/data/hugadb}
build=${2:-build/release}
work=${3:-build/hugadb-models}
if [[ ! -d "$hugadb/Data" ]]; then
  echo "train-hugadb-models: $hugadb/Data not found (HuGaDB is not part of the repository)" >&2
  exit 2
fi
tools=$(cd "$build/tools" && pwd)
mkdir -p "$work" "$root/models/hugadb"
work=$(cd "$work" && pwd)

# Every file with walking is imported, even a single flight of stairs: the
# normalisation pools each subject's level walking per leg (normalization: device).
"$tools/gait-import/gait-import" --hugadb "$hugadb" --out "$work/recordings" --min-level-walking-s 0 |
  sed "s|$root/||g" |
  tee "$root/models/hugadb/import.txt"

subjects() {  # the imported recordings of the given subjects, as a YAML list body or words
  local sep=$1
  shift
  local files=()
  for s in "$@"; do
    for activity in various walking; do
      files+=("$work"/recordings/HuGaDB_v1_"$activity"_"$(printf '%02d' "$s")"_*.csv)
    done
  done
  local IFS=$sep
  echo "${files[*]}"
}
train=$(subjects , 1 2 3 5 6)
validation=$(subjects , 7)

source "$root/models/lib/hugadb_training.sh"
for role in estimator classifier baseline; do
  hugadb_train_config "$role" "$role-hugadb-v1" "$train" "$validation" > "$work/$role.yaml"
  "$tools/gait-train/gait-train" "$work/$role.yaml" | tail -2
  cp "$work/$role.model" "$root/models/hugadb/"
done

evaluate() {  # model folder, output table
  local models=$1 out=$2
  # shellcheck disable=SC2046
  "$tools/gait-eval/gait-eval" --estimator "$models/estimator.model" --classifier "$models/classifier.model" \
    --baseline "$models/baseline.model" --normalization device --normalization-margin-samples 50 \
    --columns-by-subject --json "${out%.txt}.json" $(subjects ' ' 8 9) | tee "$out"
}
evaluate "$root/models/hugadb" "$root/models/hugadb/table2.txt"
evaluate "$root/models/sim" "$root/models/hugadb/sim-models-on-hugadb.txt"

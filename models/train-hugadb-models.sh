#!/usr/bin/env bash
# Reproduces the real-data models in models/hugadb/ from HuGaDB: imports it
# with gait-import (200 Hz, foot-IMU phase labels, corrupted/saturated
# channels excluded) and trains the estimator, the classifier and the
# no-history baseline on every subject the importer keeps, for the fixed
# number of epochs of models/lib/hugadb_training.sh (no subject is held back:
# their quality on people they never saw is the cross-validation,
# models/crossval-hugadb.sh). Also writes the simulator-trained models' Table
# II on HuGaDB subjects 8 and 9 to models/hugadb/sim-models-on-hugadb.txt.
# About 5 min on 2 cores.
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
all_subjects=(1 2 3 5 6 7 8 9)
train=$(subjects , "${all_subjects[@]}")

source "$root/models/lib/hugadb_training.sh"
declare -A model_ids=([estimator]=estimator-hugadb-v4 [classifier]=classifier-hugadb-v4 [baseline]=baseline-hugadb-v2)
for role in estimator classifier baseline; do
  hugadb_train_config "$role" "${model_ids[$role]}" "$train" "" > "$work/$role.yaml"
  "$tools/gait-train/gait-train" "$work/$role.yaml" | tail -2
  cp "$work/$role.model" "$root/models/hugadb/"
done

# The simulator models have never seen HuGaDB: any subjects are new to them.
# shellcheck disable=SC2046
"$tools/gait-eval/gait-eval" --estimator "$root/models/sim/estimator.model" \
  --classifier "$root/models/sim/classifier.model" --baseline "$root/models/sim/baseline.model" \
  --normalization device --normalization-margin-samples 50 --columns-by-subject \
  --json "$root/models/hugadb/sim-models-on-hugadb.json" $(subjects ' ' 8 9) |
  tee "$root/models/hugadb/sim-models-on-hugadb.txt"

#!/usr/bin/env bash
# How far the training seed alone moves the cross-validated figures, and what
# an ensemble of seeds buys: the protocol of models/crossval-hugadb.sh (fixed
# epochs, every other subject trains) with the paper's classifier (the
# settings before the search of models/tune-hugadb.sh) and seed 1, 2 and 3, then each
# network scored as the mean of its fold models of seeds 1 and 2, and of all
# three (gait-crossval --ensemble-with). The tables go to
# models/hugadb/crossval-seeds.txt. 20-35 min on 2 cores;
# --keep-existing-models scores fold models an earlier run left in work-dir.
# Usage: models/crossval-hugadb-seeds.sh [hugadb-dir=../shared/data/hugadb] [build-dir=build/release]
#                                        [work-dir=build/hugadb-seeds] [--keep-existing-models]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
hugadb=${1:-../shared/data/hugadb}
build=${2:-build/release}
work=${3:-build/hugadb-seeds}
keep=()
[[ ${4:-} != --keep-existing-models ]] || keep=(--keep-existing-models)
source "$root/models/lib/hugadb_training.sh"
hugadb_crossval_import crossval-hugadb-seeds "$hugadb" "$build/tools" "$work"
tools=$(cd "$build/tools" && pwd)
work=$(cd "$work" && pwd)
out=$root/models/hugadb/crossval-seeds.txt

crossval() {  # SEED [gait-crossval options...]: the folds of that seed, trained or kept
  local seed=$1 dir=$work/seed$1
  shift
  mkdir -p "$dir"
  for role in estimator classifier baseline; do
    hugadb_crossval_config "$role" "$role-hugadb" fixed "$seed" paper > "$dir/$role.yaml"
  done
  "$tools/gait-crossval/gait-crossval" --estimator-config "$dir/estimator.yaml" \
    --classifier-config "$dir/classifier.yaml" --baseline-config "$dir/baseline.yaml" --out "$dir/folds" \
    --validation-subjects 0 "${keep[@]}" "$@" "$work"/recordings/*.csv
}
table() { sed -n '/^Leave-one-subject-out/,/^changes (classifier)/p' | sed -e "s|$work/|work-dir/|g"; }

{
  echo "# The shipped cross-validation protocol (models/crossval-hugadb.sh) with three training seeds, and"
  echo "# each network as the mean of the fold models of several seeds (gait-crossval --ensemble-with)."
  for seed in 1 2 3; do
    echo
    echo "## seed $seed"
    crossval "$seed" --json "$work/seed$seed.json" | table
  done
  keep=(--keep-existing-models)
  echo
  echo "## ensemble of seeds 1 and 2"
  crossval 1 --ensemble-with "$work/seed2/folds" --json "$work/ensemble-2.json" | table
  echo
  echo "## ensemble of seeds 1, 2 and 3"
  crossval 1 --ensemble-with "$work/seed2/folds" --ensemble-with "$work/seed3/folds" \
    --json "$work/ensemble-3.json" | table
} > "$out"
echo "crossval-hugadb-seeds: wrote $out"

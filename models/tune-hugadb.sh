#!/usr/bin/env bash
# A hyper-parameter search for one network on HuGaDB (gait-tune): the shipped
# protocol's configuration with the paper's network (models/lib/hugadb_training.sh,
# "paper") as the base and first trial, the space of models/hugadb/tune-space-ROLE.yaml; every trial on
# 3 leave-one-subject-out folds, the best third on all 8. The objective,
# pooled over the folds: balanced accuracy for the classifier, the slope's
# sign on stairs for the estimator (its phase MAE already meets its target).
# Then the best and the base are cross-validated again with seeds 2 and 3,
# since the seed alone moves balanced accuracy by about 0.6 points
# (crossval-seeds.txt): a search on one seed partly picks the luckiest draw.
# The report goes to models/hugadb/tune-ROLE.txt, the best configuration to
# work-dir/search/best-ROLE.yaml. Interrupted, the same command goes on from
# work-dir/search/tune-state.yaml; a larger TRIALS extends a finished search.
# With MAX_WEIGHTS, no network with more weights is tried (gait-tune
# --max-weights: a bound on the cost per sample), and the report is
# models/hugadb/tune-ROLE-max-MAX_WEIGHTS.txt. With MAX_PHASE_MAE_RISE (the
# estimator), no trial whose phase MAE is more than that many points above the
# base configuration's can be the best (gait-tune --max-phase-mae-rise), and
# the report's name ends in -phase-MAX_PHASE_MAE_RISE.
# Usage: models/tune-hugadb.sh classifier|estimator [hugadb-dir=../shared/data/hugadb] [build-dir=build/release]
#                              [work-dir=build/hugadb-tune-ROLE[-max-MAX_WEIGHTS][-phase-RISE]] [trials=14]
#                              [max-weights=0] [max-phase-mae-rise]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
role=${1:?usage: models/tune-hugadb.sh classifier|estimator [hugadb-dir] [build-dir] [work-dir] [trials]}
hugadb=${2:-../shared/data/hugadb}
build=${3:-build/release}
max_weights=${6:-0}
max_phase_mae_rise=${7:-}
suffix=$([[ $max_weights == 0 ]] || echo "-max-$max_weights")$([[ -z $max_phase_mae_rise ]] || echo "-phase-$max_phase_mae_rise")
work=${4:-build/hugadb-tune-$role$suffix}
trials=${5:-14}
case $role in
  classifier) objective=balanced-accuracy ;;
  estimator) objective=slope-sign ;;
  *) echo "tune-hugadb: role must be classifier or estimator, got '$role'" >&2; exit 2 ;;
esac
source "$root/models/lib/hugadb_training.sh"
hugadb_crossval_import tune-hugadb "$hugadb" "$build/tools" "$work"
tools=$(cd "$build/tools" && pwd)
work=$(cd "$work" && pwd)
hugadb_crossval_config "$role" "$role-hugadb" fixed 1 paper > "$work/$role.yaml"
"$tools/gait-tune/gait-tune" --config "$work/$role.yaml" --space "$root/models/hugadb/tune-space-$role.yaml" \
  --objective "$objective" --out "$work/search" --trials "$trials" --first-rung-folds 3 --reduction 3 \
  --startup-trials 5 --seed 1 --max-weights "$max_weights" ${max_phase_mae_rise:+--max-phase-mae-rise "$max_phase_mae_rise"} \
  "$work"/recordings/*.csv | tee "$work/tune.log"
best_trial=$(sed -n 's/^best: trial \([0-9]*\),.*/\1/p' "$work/tune.log")

crossval() {  # CONFIG SEED OUT [options]: the network's folds with that seed, trained or kept
  local config=$1 seed=$2 out=$3
  shift 3
  sed "s/^seed: .*/seed: $seed/" "$config" > "$out.yaml"
  "$tools/gait-crossval/gait-crossval" "--$role-config" "$out.yaml" --validation-subjects 0 --out "$out" "$@" \
    "$work"/recordings/*.csv | sed -n '/^Leave-one-subject-out/,/^changes (classifier)/p'
}
{
  sed -n '/^gait-tune: [0-9]* trials/,$p' "$work/tune.log" | sed -e "s|$work/|work-dir/|g"
  for seed in 1 2 3; do
    for who in base best; do
      config=$work/search/best-$role.crossval.yaml trial=$best_trial
      [[ $who == best ]] || config=$work/$role.yaml trial=0
      echo
      echo "## $who (trial $trial), seed $seed"
      if [[ $seed == 1 ]]; then
        crossval "$config" 1 "$work/search/trial-$(printf %03d "$trial")" --keep-existing-models
      else
        crossval "$config" "$seed" "$work/$who-seed$seed"
      fi
    done
  done
} > "$root/models/hugadb/tune-$role$suffix.txt"
echo "tune-hugadb: wrote models/hugadb/tune-$role$suffix.txt"

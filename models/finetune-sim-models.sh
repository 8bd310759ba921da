#!/usr/bin/env bash
# The paper's proposed personalisation, measured: fine-tunes the
# simulator-trained estimator and classifier (models/sim/) on a few minutes of
# one held-out HuGaDB subject's right leg — subject 8: a stair-ascent and a
# stair-descent recording with the level walking between the flights — and
# scores the simulator models, the fine-tuned ones and the HuGaDB-trained
# ones that never saw subject 8 (the cross-validation's fold of subject 8,
# trained on the seven others) on that subject's other recordings. Writes
# models/hugadb/finetune.txt. Run models/train-hugadb-models.sh (it imports
# HuGaDB into the work folder) and models/crossval-hugadb.sh first.
# Usage: models/finetune-sim-models.sh [build-dir=build/release] [work-dir=build/hugadb-models]
#                                      [crossval-dir=build/hugadb-crossval]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:-build/release}
work=${2:-build/hugadb-models}
fold=${3:-build/hugadb-crossval}/folds/fold-hugadb-08
tools=$(cd "$build/tools" && pwd)
work=$(cd "$work" && pwd)
rec=$work/recordings
if [[ ! -f "$rec/import-report.tsv" ]]; then
  echo "finetune-sim-models: $rec has no import; run models/train-hugadb-models.sh first" >&2
  exit 2
fi
if [[ ! -f "$fold/classifier.model" ]]; then
  echo "finetune-sim-models: $fold has no models; run models/crossval-hugadb.sh first" >&2
  exit 2
fi
fold=$(cd "$fold" && pwd)
personal=("$rec/HuGaDB_v1_various_08_05_right.csv" "$rec/HuGaDB_v1_various_08_13_right.csv")
others=()
for f in "$rec"/HuGaDB_v1_various_08_*.csv; do
  [[ " ${personal[*]} " == *" $f "* ]] || others+=("$f")
done
comma_list() { local IFS=,; echo "$*"; }
validation=$(comma_list "$rec"/HuGaDB_v1_various_07_*.csv)  # early stopping on another person
train=$(comma_list "${personal[@]}")

mkdir -p "$work/finetune"
source "$root/models/lib/hugadb_training.sh"
for role in estimator classifier; do
  hugadb_train_config "$role" "$role-sim-finetuned-hugadb-08" "$train" "$validation" "$root/models/sim/$role.model" \
    > "$work/finetune/$role.yaml"
  "$tools/gait-train/gait-train" "$work/finetune/$role.yaml" | tail -2
done

{
  echo "Fine-tuning on ${#personal[@]} recordings of subject 8's right leg:"
  awk -F'\t' '$1 ~ /various_08_(05|13)/ && $2 == "right" { s += $6 } END { printf "  %.1f min of walking and stairs\n", s / 60 }' \
    "$rec/import-report.tsv"
  for set in "simulator models:$root/models/sim" "simulator models fine-tuned on subject 8:$work/finetune" \
    "HuGaDB models trained on the 7 other subjects:$fold"; do
    echo
    echo "== ${set%%:*} on subject 8's other ${#others[@]} recordings =="
    models=${set#*:}
    "$tools/gait-eval/gait-eval" --estimator "$models/estimator.model" --classifier "$models/classifier.model" \
      --normalization device --normalization-margin-samples 50 --columns-by-subject "${others[@]}" | sed -n '2,8p'
  done
} | tee "$root/models/hugadb/finetune.txt"

#!/usr/bin/env bash
# Subject 3's stair descents, recording by recording: what the fold models
# that never saw subject 3, the simulator-trained models that never saw
# HuGaDB and the shipped models trained on these very labels answer for each
# of them (the classifier's steady confusion row of the descents, the share
# it takes for ascent, the estimator's slope sign), and the cross-validation
# scored again without the two recordings whose labels the models contradict
# (various_03_05, various_03_06; the fold models unchanged). Writes
# models/hugadb/contradicting-labels.txt. Run models/crossval-hugadb.sh
# first. About 20 s on 2 cores.
# Usage: models/hugadb-contradicting-labels.sh [build-dir=build/release] [crossval-dir=build/hugadb-crossval]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:-build/release}
crossval=${2:-build/hugadb-crossval}
tools=$(cd "$build/tools" && pwd)
if [[ ! -f "$crossval/folds/fold-hugadb-03/classifier.model" ]]; then
  echo "hugadb-contradicting-labels: $crossval/folds has no fold models; run models/crossval-hugadb.sh first" >&2
  exit 2
fi
crossval=$(cd "$crossval" && pwd)
rec=$crossval/recordings
contradicting=(various_03_05 various_03_06)

# "SD row: LW n, SA n, SD n (n % taken for ascent); slope sign n %" for one recording.
descent_answers() {  # MODELS_DIR RECORDING
  "$tools/gait-eval/gait-eval" --estimator "$1/estimator.model" --classifier "$1/classifier.model" \
    --normalization device --normalization-margin-samples 50 "$2" |
    awk '/^Slope sign on stairs/ && !sign { sign = $NF }
         /^confusion, classifier, Test, steady/ { rows = 1; next }
         rows && $1 == "SD" { lw = $2; sa = $3; sd = $4; rows = 0 }
         END { printf "SD row: LW %5d, SA %5d, SD %5d (%5.1f %% taken for ascent); slope sign %6.2f %%\n",
                      lw, sa, sd, 100 * sa / (lw + sa + sd), sign }'
}

{
  echo "Subject 3's recordings with stair descent, steady gait:"
  for models in "fold models that never saw subject 3:$crossval/folds/fold-hugadb-03" \
    "simulator-trained models (never saw HuGaDB):$root/models/sim" \
    "shipped models (trained on these labels too):$root/models/hugadb"; do
    echo
    echo "-- ${models%%:*}"
    for f in "$rec"/HuGaDB_v1_various_03_*_left.csv; do
      awk -F, 'NR > 1 && $NF == "SD" { found = 1; exit } END { exit !found }' "$f" || continue
      printf '%-34s %s\n' "$(basename "$f" .csv)" "$(descent_answers "${models#*:}" "$f")"
    done
  done
  echo
  echo "Cross-validation scored again without ${contradicting[*]} (the same fold models):"
  others=()
  for f in "$rec"/*.csv; do
    keep=true
    for c in "${contradicting[@]}"; do
      [[ $(basename "$f") == "HuGaDB_v1_${c}_"* ]] && keep=false
    done
    $keep && others+=("$f")
  done
  "$tools/gait-crossval/gait-crossval" --estimator-config "$crossval/estimator.yaml" \
    --classifier-config "$crossval/classifier.yaml" --baseline-config "$crossval/baseline.yaml" \
    --out "$crossval/folds" --validation-subjects 0 --keep-existing-models \
    --json "$crossval/without-contradicting.json" "${others[@]}" |
    sed -n '/^left-out subject/,/^samples (classifier)/p'
} | tee "$root/models/hugadb/contradicting-labels.txt"

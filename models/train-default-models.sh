#!/usr/bin/env bash
# Reproduces the default models in models/sim/ from scratch: simulates 12
# subjects with gait-sim (8 train, 2 validation, 2 test, split by subject),
# trains the estimator, the classifier and the no-history baseline with the
# paper's settings, and writes their Table II to models/sim/table2.txt.
# Usage: models/train-default-models.sh [build-dir=build/release] [work-dir=build/default-models]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:-build/release}
work=${2:-build/default-models}
mkdir -p "$work"
tools=$(cd "$build/tools" && pwd)
work=$(cd "$work" && pwd)

# subject stride_s stance angle_scale stride_len_m going_m sensor_height_m misalignment_deg slope_a slope_b seed
subjects=(
  "s01 1.00 0.60 0.95 1.30 0.28 0.12 3,-5,4 20 35 1"
  "s02 1.15 0.62 1.05 1.45 0.30 0.18 -6,4,-3 25 40 2"
  "s03 1.25 0.59 1.00 1.50 0.29 0.15 8,2,6 30 18 3"
  "s04 0.95 0.61 0.90 1.25 0.27 0.20 -2,-8,2 15 32 4"
  "s05 1.10 0.60 1.10 1.40 0.31 0.13 5,6,-7 28 45 5"
  "s06 1.30 0.63 0.97 1.55 0.29 0.17 -9,3,5 22 38 6"
  "s07 1.05 0.58 1.03 1.35 0.28 0.14 4,-3,-9 35 16 7"
  "s08 1.20 0.61 0.93 1.48 0.30 0.19 -4,9,3 26 42 8"
  "v01 1.12 0.60 1.07 1.42 0.29 0.16 6,-6,1 24 36 9"
  "v02 0.98 0.62 0.96 1.28 0.28 0.13 -7,2,-5 33 19 10"
  "t01 1.08 0.61 1.02 1.38 0.30 0.15 7,-4,6 26 26 11"
  "t02 1.22 0.59 0.94 1.52 0.27 0.18 -5,7,-2 21 40 12"
)
for row in "${subjects[@]}"; do
  read -r id stride stance scale length going height misalign a b seed <<< "$row"
  # Slower up the stairs, faster down, a 180° turn on a landing between two
  # flights, and the usual pace on level ground.
  up=$(awk -v s="$stride" 'BEGIN { printf "%.2f", s + 0.15 }')
  down=$(awk -v s="$stride" 'BEGIN { printf "%.2f", s - 0.10 }')
  "$tools/gait-sim/gait-sim" --out "$work/$id.csv" --subject "$id" --seed "$seed" \
    --stride-s "$stride" --stance-fraction "$stance" --angle-scale "$scale" --stride-length-m "$length" \
    --stair-going-m "$going" --sensor-height-m "$height" --misalignment-deg "$misalign" \
    --sequence "NW:3,LW:30,SA:12@$a/$up,LW:3~180,SA:8@$a/$up,LW:15,SD:20@$a/$down,LW:15,SA:20@$b,LW:10,SD:20@$b,LW:10,NW:3" \
    > /dev/null
done

train="[s01.csv, s02.csv, s03.csv, s04.csv, s05.csv, s06.csv, s07.csv, s08.csv]"
for role in estimator classifier baseline; do
  cat > "$work/$role.yaml" <<YAML
model: $role
model_id: $role-sim-v1
output: $role.model
train: $train
validation: [v01.csv, v02.csv]
seed: 1
threads: 1  # one thread: the same model files bit for bit on every run
YAML
  "$tools/gait-train/gait-train" "$work/$role.yaml" | tail -2
  cp "$work/$role.model" "$root/models/sim/"
done

cd "$work"
"$tools/gait-eval/gait-eval" --estimator estimator.model --classifier classifier.model --baseline baseline.model \
  --train s01.csv s02.csv s03.csv s04.csv s05.csv s06.csv s07.csv s08.csv --validation v01.csv v02.csv \
  --json "$root/models/sim/table2.json" --figure "$root/models/sim/figure-t01.svg" --figure-from-s 25 \
  --figure-to-s 75 t01.csv t02.csv | tee "$root/models/sim/table2.txt"

#!/usr/bin/env bash
# HuGaDB through gait-import and the shipped real-data models (models/hugadb):
# the import writes the recordings and a report that names every exclusion,
# and the models' Table II on the held-out subjects 8 and 9 stays where
# docs/real-data.md says it is (phase MAE within the 3.5 % target; mode
# accuracy guarded at what was measured: the 99 % target is not met yet).
# Skips (77) when the data is absent.
# Usage: gait_import.sh <tools-build-dir> <work-dir> <hugadb-dir> <models-dir>
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/skip.sh"
tools=$1
work=$2
hugadb=$3
models=$4
min_accuracy=93.3  # the steady-gait accuracy measured on subjects 8 and 9 (94.31 %), less 1 point
if [ ! -d "$hugadb/Data" ]; then
  skip_without_data "$hugadb not found (real data is not part of the repository; see docs/real-data.md)"
fi
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$tools/gait-import/gait-import" --hugadb "$hugadb" --out recordings --min-level-walking-s 0 > import.out || { cat import.out; fail "import"; }
cat import.out
grep -q "200 files read, 159 recordings written" import.out || fail "expected 159 recordings from the 200 files"
report=recordings/import-report.tsv
[ "$(tail -n +2 $report | wc -l)" -eq 400 ] || fail "the report must have a row per file and leg (400)"
awk -F'\t' 'NR > 1 && $3 == "excluded" && $4 == "" { print; bad = 1 } END { exit bad }' $report ||
  fail "an excluded recording without a reason"
grep -q "corrupted_gyro.tsv lists the right_shank gyroscope" $report || fail "listed corruption not reported"
grep -q "shank gyroscope at full scale" $report || fail "unlisted x10 gyroscopes not detected"
grep -q "shank accelerometer saturated" $report || fail "accelerometer saturation not reported"
head -2 recordings/HuGaDB_v1_various_08_05_right.yaml > /dev/null || fail "metadata file missing"
echo "PASS: import with every exclusion named"

files=()
shopt -s nullglob
for s in 08 09; do files+=(recordings/HuGaDB_v1_{various,walking}_"$s"_*.csv); done
shopt -u nullglob
"$tools/gait-eval/gait-eval" --estimator "$models/estimator.model" --classifier "$models/classifier.model" \
  --baseline "$models/baseline.model" --normalization device --normalization-margin-samples 50 --columns-by-subject \
  "${files[@]}" > table2.out
cat table2.out
# The Test column of the steady-gait table (its first block).
value() { awk -v label="$1" 'index($0, label) == 1 && !done { print $(NF - 2); done = 1 }' table2.out; }
phase=$(value "Gait phase  300 ms  MAE in %")
accuracy=$(value "Loc. mode   300 ms  accuracy in %")
sign=$(value "Slope sign on stairs  correct in %")
awk -v p="$phase" 'BEGIN { exit !(p <= 3.5) }' || fail "phase MAE $phase % above the 3.5 % target"
awk -v a="$accuracy" -v min="$min_accuracy" 'BEGIN { exit !(a >= min) }' ||
  fail "accuracy $accuracy % below the guard of $min_accuracy %"
awk -v s="$sign" 'BEGIN { exit !(s >= 96.0) }' || fail "slope sign right on only $sign % of stair samples"
echo "PASS: Table II on held-out subjects: phase MAE $phase %, accuracy $accuracy %, slope sign $sign %"

set +e
"$tools/gait-import/gait-import" --hugadb "$work/nowhere" --out x > bad.out 2> bad.err
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "nowhere/Data: not a directory" bad.err || fail "missing folder: exit $rc, $(cat bad.err)"
echo "PASS: bad input named, exit 2"

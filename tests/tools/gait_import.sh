#!/usr/bin/env bash
# HuGaDB through gait-import and the shipped real-data models (models/hugadb):
# the import writes the recordings and a report that names every exclusion;
# the models were trained on every subject's recordings of this import, and
# they still fit subjects 8 and 9 as well as when they were trained (their
# figures for people they never saw are the cross-validation's,
# models/crossval-hugadb.sh, too long for the suite). Skips (77) when the
# data is absent.
# Usage: gait_import.sh <tools-build-dir> <work-dir> <hugadb-dir> <models-dir>
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/skip.sh"
tools=$1
work=$2
hugadb=$3
models=$4
# Measured on subjects 8 and 9 when the models were trained: phase MAE 1.83 %,
# accuracy 98.51 %, slope sign 99.86 %; each guard is that less a margin.
max_phase=2.4
min_accuracy=97.5
min_sign=99.0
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

for subject in 01 02 03 05 06 07 08 09; do
  for model in estimator classifier baseline; do
    header_bytes=$(grep -a -m1 "^header_bytes:" "$models/$model.model" | awk '{ print $2 }')
    header=$(head -c "$header_bytes" "$models/$model.model")
    grep -q "HuGaDB_v1_[a-z]*_${subject}_" <<< "$header" || fail "$model.model was not trained on subject $subject"
  done
done
echo "PASS: the shipped models were trained on all eight subjects"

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
awk -v p="$phase" -v max="$max_phase" 'BEGIN { exit !(p <= max) }' || fail "phase MAE $phase % above the guard of $max_phase %"
awk -v a="$accuracy" -v min="$min_accuracy" 'BEGIN { exit !(a >= min) }' ||
  fail "accuracy $accuracy % below the guard of $min_accuracy %"
awk -v s="$sign" -v min="$min_sign" 'BEGIN { exit !(s >= min) }' || fail "slope sign right on only $sign % of stair samples"
echo "PASS: the shipped models on subjects 8 and 9: phase MAE $phase %, accuracy $accuracy %, slope sign $sign %"

set +e
"$tools/gait-import/gait-import" --hugadb "$work/nowhere" --out x > bad.out 2> bad.err
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "nowhere/Data: not a directory" bad.err || fail "missing folder: exit $rc, $(cat bad.err)"
echo "PASS: bad input named, exit 2"

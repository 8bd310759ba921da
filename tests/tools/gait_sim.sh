#!/usr/bin/env bash
# gait-sim writes a recording that the recording reader, gait-label and
# gait-train accept, and rejects bad arguments with one line and exit code 2.
# Usage: gait_sim.sh <tools-build-dir> <work-dir>
set -euo pipefail
tools=$1
work=$2
sim="$tools/gait-sim/gait-sim"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$sim" --out a.csv --sequence "NW:2,LW:12,SA:8@25,LW:6,SD:8@40" --seed 3 > a.out
grep -q "wrote a.csv" a.out || fail "no summary line"
[ -s a.yaml ] || fail "no metadata file"
head -1 a.csv | grep -q "heel_force,ball_force,toe_force,phase_percent,slope_deg,mode,button" || fail "columns missing"
grep -qE ",25,SA,(SA)?$" a.csv || fail "no stair ascent rows labelled +25°"
grep -qE ",-40,SD,(SD)?$" a.csv || fail "no stair descent rows labelled -40°"
[ "$(grep -cE ',(LW|SA|SD)$' a.csv)" -eq 4 ] || fail "expected 4 button presses: walking starts, SA, LW, SD"
"$sim" --out b.csv --sequence "NW:2,LW:12,SA:8@25,LW:6,SD:8@40" --seed 3 > /dev/null
cmp -s a.csv b.csv || fail "same seed gave a different recording"
echo "PASS: simulated recording is labelled and deterministic"

printf 'model: classifier\noutput: c.model\ntrain: [a.csv]\nvalidation: [b.csv]\nmax_epochs: 1\n' > c.yaml
"$tools/gait-train/gait-train" c.yaml > /dev/null || fail "gait-train refused a simulated recording"
echo "PASS: gait-train trains on it"

"$tools/gait-label/gait-label" a.csv --out labelled.csv --stair-slope-deg 30 > label.out
grep -q "strides kept" label.out || fail "gait-label printed no report"
grep -qE ",30,SA,(SA)?$" labelled.csv || fail "gait-label wrote no +30° slope labels"
"$tools/gait-label/gait-label" a.csv --out from-button.csv --mode-from-button > /dev/null || fail "--mode-from-button failed"
set +e
"$tools/gait-label/gait-label" missing.csv --out x.csv > /dev/null 2> err.txt
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "missing.csv: recording not found" err.txt || fail "gait-label on a missing file: exit $rc, '$(cat err.txt)'"
echo "PASS: gait-label labels a simulated recording and names a missing file"

"$sim" --out pair.csv --side both --stance-asymmetry 0.04 --seed 5 \
  --sequence "NW:2.2,LW:6.6,SA:4.4@30/1.3,LW:2.2~180,SD:4.4/0.9,NW:2.2" > pair.out
[ "$(grep -c "wrote pair-" pair.out)" -eq 2 ] || fail "--side both should write two recordings"
grep -q "side: left" pair-left.yaml && grep -q "side: right" pair-right.yaml || fail "sides not in the metadata"
first_step() { awk -F, 'NR > 1 && $13 == "LW" { print $1; exit }' "$1"; }
lag=$(awk -v l="$(first_step pair-left.csv)" -v r="$(first_step pair-right.csv)" 'BEGIN { printf "%.2f", l - r }')
[ "$lag" = "0.55" ] || fail "the left leg should start walking half a stride (0.55 s) after the right, got $lag s"
[ "$(grep -cE ',(LW|SA|SD)$' pair-left.csv)" -eq "$(grep -cE ',(LW|SA|SD)$' pair-right.csv)" ] ||
  fail "both legs should carry the same button presses"
echo "PASS: both legs, the left half a stride behind, one button"

for bad in "LW:ten" "XX:3" "SA:5@90" "" "SA:5~90" "LW:5/3" "LW:5/x"; do
  set +e
  "$sim" --out bad.csv --sequence "$bad" > /dev/null 2> err.txt
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "--sequence '$bad' exited $rc, expected 2"
  [ "$(wc -l < err.txt)" -eq 1 ] || fail "--sequence '$bad' printed $(wc -l < err.txt) error lines"
  echo "PASS: $(cat err.txt)"
done
for bad in "--misalignment-deg 1,2" "--acc-bias-mps2 1,x,0" "--gyro-bias-radps 0,0,0,1" "--shank-length-m 2"; do
  set +e
  # shellcheck disable=SC2086  # the option and its value are two words
  "$sim" --out bad.csv $bad > /dev/null 2> err.txt
  rc=$?
  set -e
  [ "$rc" -eq 2 ] && [ "$(wc -l < err.txt)" -eq 1 ] || fail "'$bad' exited $rc: $(cat err.txt)"
  echo "PASS: $(cat err.txt)"
done
"$sim" --out biased.csv --sequence "NW:2" --acc-bias-mps2 0.5,0,0 --acc-noise-mps2 0 > /dev/null
awk -F, 'NR == 2 { exit !($2 == 0.5) }' biased.csv || fail "accelerometer bias not applied"
echo "gait_sim: all checks passed"

#!/usr/bin/env bash
# gait-realism on the real HuGaDB recordings: the simulator's mean sagittal
# angular rate correlates ≥ 0.85 with HuGaDB's in every mode, also for the
# subjects the stair curves were not fitted to; the outputs are complete; bad
# input is one line and exit code 2. Skips (77) when ../shared/data is absent.
# Usage: gait_realism.sh <tools-build-dir> <work-dir> <hugadb-dir>
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/skip.sh"
tools=$1
work=$2
hugadb=$3
tool="$tools/gait-realism/gait-realism"
if [ ! -d "$hugadb/Data" ]; then
  skip_without_data "$hugadb not found (real data is not part of the repository; see docs/simulator.md#realism)"
fi
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$tool" --hugadb "$hugadb" --require-gyro-correlation 0.85 --json all.json --plot all.svg --curves-csv all.csv \
  > all.out || { cat all.out; fail "correlation below 0.85 on all subjects"; }
cat all.out
grep -q '"SD": {"real_strides"' all.json || fail "JSON lacks stair descent"
grep -q '</svg>' all.svg || fail "plot incomplete"
[ "$(wc -l < all.csv)" -eq $((1 + 3 * 3 * 101)) ] || fail "curves CSV should have 3 modes x 3 channels x 101 points"
echo "PASS: all subjects"

"$tool" --hugadb "$hugadb" --subjects 6,7,8,9 --require-gyro-correlation 0.85 > held_out.out \
  || { cat held_out.out; fail "correlation below 0.85 on the subjects the stair curves were not fitted to"; }
cat held_out.out
echo "PASS: held-out subjects 6-9"

set +e
"$tool" --hugadb "$work/nowhere" > bad.out 2> bad.err
rc=$?
set -e
[ $rc -eq 2 ] || fail "missing folder: exit $rc, expected 2"
[ "$(wc -l < bad.err)" -eq 1 ] && grep -q "nowhere/Data: not a directory" bad.err || fail "bad error: $(cat bad.err)"
set +e
"$tool" --hugadb "$hugadb" --subjects 1,x > bad.out 2> bad.err
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "\-\-subjects: 'x'" bad.err || fail "bad --subjects: exit $rc, $(cat bad.err)"
echo "PASS: bad input named, exit 2"

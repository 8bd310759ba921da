#!/usr/bin/env bash
# The foot-IMU event detector against IPOL's hand-checked footsteps
# (../shared/data/ipol-foot-events): median timing errors within the 20 ms
# target for liftoff and touchdown, on all subjects and on the held-out
# subjects 7-12. Missed + extra events are reported and must not grow past
# what was measured (4.05 % all, 5.12 % held out; the target of issue 5 is 2 %,
# not met yet).
# Skips (77) when the data is absent.
# Usage: gait_foot_events.sh <tools-build-dir> <work-dir> <ipol-dir>
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/skip.sh"
tools=$1
work=$2
ipol=$3
tool="$tools/gait-foot-events/gait-foot-events"
if [ ! -d "$ipol/GaitData" ]; then
  skip_without_data "$ipol not found (real data is not part of the repository; see docs/labelling.md#foot-imu)"
fi
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$tool" --ipol "$ipol" --require-median-ms 20 --json events.json --misses misses.tsv > events.out || { cat events.out; fail "median above 20 ms"; }
cat events.out
awk '/^all subjects|^held out/ { gsub("%", "", $NF); if ($NF + 0 > 5.6) { print "missed + extra " $NF " %"; bad = 1 } }
     END { exit bad }' events.out || fail "missed + extra events grew beyond the measured 4.05-5.12 %"
grep -q '"held out (7-12)": {"events": ' events.json || fail "JSON lacks the held-out subjects"
listed=$(($(wc -l < misses.tsv) - 1))
counted=$(awk '/^all subjects/ { print $(NF - 2) + $(NF - 1) }' events.out)
[ "$listed" -eq "$counted" ] || fail "misses.tsv lists $listed events, the table counts $counted missed + extra"
echo "PASS: foot-IMU events within 20 ms (median) of IPOL's hand-checked ones"

set +e
"$tool" --ipol "$work/nowhere" > bad.out 2> bad.err
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "nowhere/GaitData: not a directory" bad.err || fail "missing folder: exit $rc, $(cat bad.err)"
echo "PASS: bad input named, exit 2"

#!/usr/bin/env bash
# The wall clock (CLOCK_REALTIME) steps by an hour while the pipeline runs:
# first on every process at once (one host's clock, forward then back), then
# on the estimator and the classifier only (the companion's clock disagreeing
# with the bridge's by an hour, ahead and then behind). libfaketime stands in
# for the step, so the test machine's own clock is left alone; CLOCK_MONOTONIC
# is not faked. Reported per stretch as in the lossy-network test: valid
# answers at the MCU and their age. Asserted: no valid answer older than the
# bridge's max_age_ms (30 ms) by its stamp, and every stretch at least 95 %
# valid — a clock step neither makes a stale answer look fresh nor a fresh
# one stale; the recorder, whose log times follow its wall clock, still
# writes whole files with every sample. Skips (77) without libfaketime.
source "$(dirname "$0")/lib.sh" "$1" "$2" 75
FAKETIME_LIB=/usr/lib/x86_64-linux-gnu/faketime/libfaketimeMT.so.1
[[ -e $FAKETIME_LIB ]] || skip_without_tool "clock steps need libfaketime (apt install faketime)"

# faked FILE COMMAND...: execs COMMAND with its wall clock offset by what FILE says (re-read every
# second); run by start in its own subshell, so the pid stays the service's.
faked() {
  local file=$1
  shift
  exec env LD_PRELOAD="$FAKETIME_LIB" FAKETIME_TIMESTAMP_FILE="$file" FAKETIME_CACHE_DURATION=1 \
    FAKETIME_DONT_FAKE_MONOTONIC=1 FAKETIME_DONT_RESET=1 "$@"
}
BRIDGE_CLOCK=$WORK/bridge-clock.rc
COMPANION_CLOCK=$WORK/companion-clock.rc
echo "+0" > "$BRIDGE_CLOCK"
echo "+0" > "$COMPANION_CLOCK"

make_walk NW:2,LW:40
start estimator faked "$COMPANION_CLOCK" "$ESTIMATOR" -c "$WORK/estimator.yaml" \
  --calibration-file "$WORK/calibration.yaml"
start classifier faked "$COMPANION_CLOCK" "$CLASSIFIER" -c "$WORK/classifier.yaml"
start recorder faked "$COMPANION_CLOCK" "$BUILD_DIR/services/recorder/recorder" -c "$WORK/recorder.yaml" \
  -o "$WORK/recordings"
start bridge faked "$BRIDGE_CLOCK" "$BRIDGE" -c "$WORK/sensor_bridge.yaml" --serial-device "$WORK/mcu"
wait_for_log estimator "running:"
wait_for_log classifier "running:"
wait_for_log bridge "link:"
wait_for_log recorder "recording to"
start mcu_sim "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 \
  --print-every-s 0 --uplink-log "$WORK/uplink.csv" --downlink-log "$WORK/downlink.csv"
sleep 7.5  # 2 s standing, 4 s walking
set_clocks() {  # BRIDGE_OFFSET COMPANION_OFFSET
  echo "$1" > "$BRIDGE_CLOCK"
  echo "$2" > "$COMPANION_CLOCK"
}
# NAME:BRIDGE_OFFSET:COMPANION_OFFSET, 5 s each (the files are re-read within 1 s).
run_stretches 5 set_clocks before:+0:+0 host+1h:+1h:+1h host-back:+0:+0 companion+1h:+0:+1h companion-1h:+0:-1h \
  after:+0:+0
wait "$PID_mcu_sim" || fail "gait-mcu-sim failed"
stop bridge
stop estimator
stop classifier
stop recorder

python3 "$SOURCE_DIR/tests/integration/downlink_timeliness.py" "$WORK/uplink.csv" "$WORK/downlink.csv" \
  "${STRETCH_WINDOWS[@]}" --max-bridge-age-ms 30 | tee "$WORK/timeliness.txt" || fail "a valid answer was stale"
awk 'NR > 1 { gsub(/[(]/, "", $4); if ($4 + 0 < 95.0) { print $1 ": " $4 " % valid"; bad = 1 } } END { exit bad }' \
  "$WORK/timeliness.txt" || fail "a clock step cost valid answers"

# The recorder stamps log times with its wall clock: they jump with it, and
# the files must still be whole and hold every sample, in seq order.
EXPORT=$BUILD_DIR/tools/gait-export/gait-export
samples=$(($(wc -l < "$WORK/walk.csv") - 1))
recorded=0
for recording in "$WORK"/recordings/*.mcap; do
  "$EXPORT" "$recording" --summary > "$WORK/summary.txt" || fail "$recording unreadable"
  grep -q "complete" "$WORK/summary.txt" || fail "$recording is not complete"
  "$EXPORT" "$recording" --out "$WORK/exported.csv" > /dev/null || fail "gait-export of $recording failed"
  recorded=$((recorded + $(wc -l < "$WORK/exported.csv") - 1))
done
echo "recorded $recorded of $samples samples in $(ls "$WORK"/recordings/*.mcap | wc -l) file(s)"
[[ $recorded -eq $samples ]] || fail "the recordings hold $recorded of the $samples samples"
echo "PASSED"

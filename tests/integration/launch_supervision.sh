#!/usr/bin/env bash
# deploy/launch.sh supervising a whole role, with kill -9 of the estimator,
# then the classifier, the recorder and the live view, mid-walk:
#  - estimator and classifier: the bridge's downlink turns invalid within two
#    deadline periods (20 ms); the launcher restarts the killed one and
#    nothing else; valid estimates resume within 2 s of the kill (0.5 s
#    back-off, start-up, then the bridge's recent samples rebuild its
#    pseudo-integrators: no 3 s of settling, docs/reliability.md);
#  - recorder: its file is readable and ends at most 100 ms before the kill;
#    the restarted recorder writes a new file;
#  - live view: restarted like the others.
# SIGTERM to the launcher stops every service and exits 0; a runtime failure
# (exit 1, injected) is restarted; --keep-cpus-awake holds the CPUs' wake-up
# latency at 0 while the role runs; a role with a broken configuration exits 2.
source "$(dirname "$0")/lib.sh" "$1" "$2" 49
LAUNCH=$SOURCE_DIR/deploy/launch.sh
LOG=$WORK/launch/launch.log

make_walk NW:2,LW:30
"$LAUNCH" all --config-dir "$WORK" --bin-dir "$BUILD_DIR" --log-dir "$WORK/launch" --serial-device "$WORK/mcu" \
  --calibration-file "$WORK/calibration.yaml" > "$WORK/launcher.log" 2>&1 &
launcher=$!
PIDS+=("$launcher")
wait_until_serving 20 "$WORK"/launch/{estimator,classifier,sensor_bridge,recorder,live_view}.log
start mcu_sim "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 \
  --print-every-s 4 --downlink-log "$WORK/downlink.csv"
sleep 8
estimator_killed_ms=$(monotonic_ms)
kill_service estimator
sleep 8
classifier_killed_ms=$(monotonic_ms)
kill_service classifier
sleep 6
kill_service recorder
recorder_killed_ns=$(date +%s%N)  # just after: the loss below is an upper bound
kill_service live_view
wait "$PID_mcu_sim" || fail "gait-mcu-sim failed"

kill -TERM "$launcher"
rc=0
wait "$launcher" || rc=$?
cat "$LOG"
[[ $rc -eq 0 ]] || fail "the launcher exited $rc after SIGTERM"
pgrep -f "$WORK/(estimator|classifier|sensor_bridge|recorder|live_view).yaml" &&
  fail "services still running after the launcher stopped"
[[ $(grep -c "died" "$LOG") -eq 4 ]] || fail "expected exactly four deaths"
for service in estimator classifier recorder live_view; do
  grep -q "$service died (exit 137); restart in 0.5 s" "$LOG" || fail "the $service was not restarted"
  [[ $(grep -c "$service started" "$LOG") -eq 2 ]] || fail "the $service should have started twice"
done
[[ $(grep -c "sensor_bridge started" "$LOG") -eq 1 ]] || fail "the sensor_bridge was restarted"
echo "PASS: the launcher restarted each killed service alone; SIGTERM stopped all, exit 0"

# Measured from the last valid answer before each outage (at most one sample
# period before the kill): the first stretch of more than 100 ms without a
# valid answer from the moment of the kill on.
for service in estimator classifier; do
  killed_ms_var=${service}_killed_ms
  read -r last_valid first_invalid next_valid <<< "$(downlink_outage "$WORK/downlink.csv" 1 100 "${!killed_ms_var}")"
  detection_ms=$(awk -v a="$last_valid" -v b="$first_invalid" 'BEGIN { printf "%.1f", b - a }')
  resume_ms=$(awk -v a="$last_valid" -v r="$next_valid" 'BEGIN { printf "%.0f", r - a }')
  echo "$service killed: last valid → first invalid ${detection_ms} ms (limit 20); valid again after" \
    "${resume_ms} ms (limit 2000)"
  awk -v d="$detection_ms" 'BEGIN { exit !(d > 0 && d <= 20.0) }' || fail "downlink not invalid within 20 ms"
  awk -v r="$resume_ms" -v n="$next_valid" 'BEGIN { exit !(n > 0 && r <= 2000) }' ||
    fail "valid estimates did not resume within 2 s"
done

mapfile -t files < <(ls "$WORK"/recordings/*.mcap)
[[ ${#files[@]} -eq 2 ]] || fail "expected the killed recorder's file and its successor's, found ${#files[@]}"
"$BUILD_DIR/tools/gait-export/gait-export" --summary "${files[0]}" > "$WORK/killed.txt" 2>&1 ||
  fail "the killed recorder's file is unreadable: $(cat "$WORK/killed.txt")"
cat "$WORK/killed.txt"
last_ns=$(sed -n 's/.*log time [0-9]* \.\. \([0-9]*\) ns.*/\1/p' "$WORK/killed.txt")
lost_ms=$(awk -v k="$recorder_killed_ns" -v l="$last_ns" 'BEGIN { printf "%.0f", (k - l) / 1e6 }')
echo "recorder killed: its file ends ${lost_ms} ms before the kill (limit 100)"
awk -v l="$lost_ms" 'BEGIN { exit !(l <= 100) }' || fail "more than 100 ms lost when the recorder was killed"
"$BUILD_DIR/tools/gait-export/gait-export" --summary "${files[1]}" | grep -q "gait/imu" ||
  fail "the restarted recorder wrote no samples"
echo "PASS: the killed recorder's file is readable to ${lost_ms} ms before the kill; its successor writes a new file"

# Mode-button presses reach the export at the sample they were pressed on:
# gait-mcu-sim → the bridge (ModeLabel.seq = that sample) → recorder → gait-export.
"$BUILD_DIR/tools/gait-export/gait-export" "${files[0]}" --out "$WORK/first.csv" > /dev/null ||
  fail "gait-export of the first file failed"
presses() {  # CSV [UNTIL_S]: "time mode" of each button press (the last column)
  awk -F, -v until="${2:-1e9}" 'NR == 1 { if ($NF != "button") exit } NR > 1 && $NF != "" && $1 <= until { print $1, $NF }' "$1"
}
exported_until=$(tail -1 "$WORK/first.csv" | cut -d, -f1)
expected=$(presses "$WORK/walk.csv" "$exported_until")
recorded=$(presses "$WORK/first.csv")
echo "button presses in the walk: $(echo $expected); in the recording: $(echo $recorded)"
[[ -n $expected && "$recorded" == "$expected" ]] || fail "the presses are not at the samples they were pressed on"
echo "PASS: button presses land on their samples"

# A runtime failure (exit 1) of each service, injected 3 s after each start:
# restarted every time, never taken for a configuration error. With
# --keep-cpus-awake: the CPUs' wake-up latency is held at 0 while the role
# runs, and released when it stops.
keep_awake=()
[[ -w /dev/cpu_dma_latency ]] && keep_awake=(--keep-cpus-awake) ||
  echo "SKIP part: --keep-cpus-awake needs a writable /dev/cpu_dma_latency (root)"
cpu_latency_us() { [[ ${#keep_awake[@]} -eq 0 ]] || od -An -t d4 /dev/cpu_dma_latency | tr -d ' '; }
cpu_latency_before=$(cpu_latency_us)
GAITDDS_INJECT_RUNTIME_FAILURE_AFTER_S=3 "$LAUNCH" companion --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/failing" --calibration-file "$WORK/calibration.yaml" "${keep_awake[@]}" > "$WORK/failing.log" 2>&1 &
launcher=$!
PIDS+=("$launcher")
sleep 9
cpu_latency_running=$(cpu_latency_us)
kill -TERM "$launcher"
rc=0
wait "$launcher" || rc=$?
cpu_latency_after=$(cpu_latency_us)
cat "$WORK/failing/launch.log"
if [[ ${#keep_awake[@]} -gt 0 ]]; then
  echo "CPU wake-up latency request: ${cpu_latency_before} us before, ${cpu_latency_running} us while running," \
    "${cpu_latency_after} us after"
  [[ $cpu_latency_running -eq 0 ]] || fail "--keep-cpus-awake: /dev/cpu_dma_latency is $cpu_latency_running while running"
  [[ $cpu_latency_after -eq $cpu_latency_before ]] ||
    fail "--keep-cpus-awake: /dev/cpu_dma_latency is $cpu_latency_after after the launcher stopped, $cpu_latency_before before"
  echo "PASS: --keep-cpus-awake held the CPUs' wake-up latency at 0 while the role ran, and released it"
fi
[[ $rc -eq 0 ]] || fail "the launcher exited $rc after SIGTERM (runtime failures)"
for service in estimator classifier recorder; do
  grep -q "$service died (exit 1); restart in 0.5 s" "$WORK/failing/launch.log" ||
    fail "the $service's runtime failure was not restarted"
  [[ $(grep -c "$service started" "$WORK/failing/launch.log") -ge 2 ]] || fail "the $service was not started again"
  grep -q "runtime failure: injected by GAITDDS_INJECT_RUNTIME_FAILURE_AFTER_S" "$WORK/failing/$service.log" ||
    fail "the $service did not log its runtime failure"
done
grep -q "refused to start" "$WORK/failing/launch.log" && fail "a runtime failure was taken for a configuration error"
echo "PASS: runtime failures (exit 1) were restarted"

mkdir -p "$WORK/broken"
sed 's|^model: .*|model: /nonexistent/estimator.model|' "$WORK/estimator.yaml" > "$WORK/broken/estimator.yaml"
cp "$WORK/classifier.yaml" "$WORK/recorder.yaml" "$WORK/live_view.yaml" "$WORK/broken/"
rc=0
timeout 30 "$LAUNCH" companion --config-dir "$WORK/broken" --bin-dir "$BUILD_DIR" --log-dir "$WORK/broken-logs" \
  > "$WORK/broken.log" 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "a broken configuration: launcher exit $rc, expected 2"
grep -q "estimator refused to start (exit 2.*/nonexistent/estimator.model" "$WORK/broken-logs/launch.log" ||
  fail "the refusal and its reason are not in the launcher's log: $(grep refused "$WORK/broken-logs/launch.log")"
grep -q "/nonexistent/estimator.model" "$WORK/broken-logs/estimator.log" || fail "the estimator did not name the model"
echo "PASS: a broken configuration stops the role with exit 2, naming the file"
echo "PASSED"

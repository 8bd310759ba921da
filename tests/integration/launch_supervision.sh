#!/usr/bin/env bash
# deploy/launch.sh supervising a whole role: kill -9 the estimator mid-walk;
# the bridge's downlink must turn invalid within two deadline periods (20 ms),
# the launcher must restart the estimator (and nothing else), and valid
# estimates must resume once the restarted estimator's pseudo-integrators
# have settled: within 5 s of the kill (0.5 s back-off, start-up, 3 s
# settling; the 2 s of the deployment issue are not met, docs/services.md). SIGTERM to the launcher stops
# every service and exits 0; a role with a broken configuration exits 2.
source "$(dirname "$0")/lib.sh" "$1" "$2" 49
LAUNCH=$SOURCE_DIR/deploy/launch.sh

make_walk NW:2,LW:16
"$LAUNCH" all --config-dir "$WORK" --bin-dir "$BUILD_DIR" --log-dir "$WORK/launch" --serial-device "$WORK/mcu" \
  --calibration-file "$WORK/calibration.yaml" > "$WORK/launcher.log" 2>&1 &
launcher=$!
PIDS+=("$launcher")
for service in estimator classifier sensor_bridge; do
  deadline=$((SECONDS + 20))
  until grep -q "running:\|link:" "$WORK/launch/$service.log" 2> /dev/null; do
    [[ $SECONDS -lt $deadline ]] || fail "$service did not start under the launcher"
    sleep 0.1
  done
done
start mcu_sim "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 \
  --print-every-s 2 --downlink-log "$WORK/downlink.csv"
sleep 8
estimator_pid=$(pgrep -f "services/estimator/estimator -c $WORK/estimator.yaml")
[[ -n $estimator_pid ]] || fail "no estimator process"
kill -KILL "$estimator_pid"
wait "$PID_mcu_sim" || fail "gait-mcu-sim failed"

kill -TERM "$launcher"
rc=0
wait "$launcher" || rc=$?
cat "$WORK/launch/launch.log"
[[ $rc -eq 0 ]] || fail "the launcher exited $rc after SIGTERM"
pgrep -f "$WORK/(estimator|classifier|sensor_bridge|recorder).yaml" && fail "services still running after the launcher stopped"
[[ $(grep -c "died" "$WORK/launch/launch.log") -eq 1 ]] || fail "expected exactly one death (the estimator)"
grep -q "estimator died (exit 137); restart in 0.5 s" "$WORK/launch/launch.log" || fail "the estimator was not restarted"
[[ $(grep -c "estimator started" "$WORK/launch/launch.log") -eq 2 ]] || fail "the estimator should have started twice"
for service in classifier sensor_bridge recorder; do
  [[ $(grep -c "$service started" "$WORK/launch/launch.log") -eq 1 ]] || fail "$service was restarted"
done
echo "PASS: the launcher restarted the killed estimator and nothing else; SIGTERM stopped all, exit 0"

# Measured from the last valid answer before the outage (at most one sample
# period before the kill).
read -r last_valid first_invalid next_valid <<< "$(downlink_outage "$WORK/downlink.csv")"
detection_ms=$(awk -v a="$last_valid" -v b="$first_invalid" 'BEGIN { printf "%.1f", b - a }')
resume_ms=$(awk -v a="$last_valid" -v r="$next_valid" 'BEGIN { printf "%.0f", r - a }')
echo "estimator killed: last valid → first invalid ${detection_ms} ms (limit 20); valid again after ${resume_ms} ms (limit 5000)"
awk -v d="$detection_ms" 'BEGIN { exit !(d > 0 && d <= 20.0) }' || fail "downlink not invalid within 20 ms"
awk -v r="$resume_ms" -v n="$next_valid" 'BEGIN { exit !(n > 0 && r <= 5000) }' || fail "valid estimates did not resume within 5 s"

mkdir -p "$WORK/broken"
sed 's|^model: .*|model: /nonexistent/estimator.model|' "$WORK/estimator.yaml" > "$WORK/broken/estimator.yaml"
cp "$WORK/classifier.yaml" "$WORK/recorder.yaml" "$WORK/broken/"
rc=0
timeout 30 "$LAUNCH" companion --config-dir "$WORK/broken" --bin-dir "$BUILD_DIR" --log-dir "$WORK/broken-logs" \
  > "$WORK/broken.log" 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "a broken configuration: launcher exit $rc, expected 2"
grep -q "estimator refused to start (exit 2" "$WORK/broken-logs/launch.log" || fail "the refusal is not logged"
grep -q "/nonexistent/estimator.model" "$WORK/broken-logs/estimator.log" || fail "the estimator did not name the model"
echo "PASS: a broken configuration stops the role with exit 2, naming the file"
echo "PASSED"

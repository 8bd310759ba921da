#!/usr/bin/env bash
# deploy/launch.sh --realtime-priority P schedules each service for its part:
#  - the control path (sensor_bridge, estimator, classifier): SCHED_FIFO at P,
#    every thread (Fast DDS's receive and event threads included);
#  - the recorder: SCHED_FIFO at P-1, so that it never holds a core an answer
#    is waiting for, yet stays above everything not real-time;
#  - the live view: normal scheduling;
#  - a restarted service gets its scheduling again;
#  - a priority the recorder cannot sit below (1) is refused with exit 2.
# SCHED_FIFO needs root or CAP_SYS_NICE: without it the test skips (77).
source "$(dirname "$0")/lib.sh" "$1" "$2" 89
LAUNCH=$SOURCE_DIR/deploy/launch.sh
PRIORITY=20

if ! chrt -f "$PRIORITY" true 2> /dev/null; then
  skip_without_tool "SCHED_FIFO is not permitted here (needs root or CAP_SYS_NICE)"
fi

rc=0
"$LAUNCH" all --config-dir "$WORK" --bin-dir "$BUILD_DIR" --log-dir "$WORK/refused" --realtime-priority 1 \
  > "$WORK/refused.log" 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "--realtime-priority 1 should be refused with exit 2, got $rc"
grep -q "must be 2-99" "$WORK/refused.log" || fail "the refusal does not say why: $(cat "$WORK/refused.log")"
echo "PASS: --realtime-priority 1 refused (exit 2): the recorder could not run below the control path"

"$LAUNCH" all --config-dir "$WORK" --bin-dir "$BUILD_DIR" --log-dir "$WORK/launch" --serial-device "$WORK/mcu" \
  --calibration-file "$WORK/calibration.yaml" --realtime-priority "$PRIORITY" > "$WORK/launcher.log" 2>&1 &
launcher=$!
PIDS+=("$launcher")
wait_until_serving 20 "$WORK"/launch/{estimator,classifier,sensor_bridge,recorder,live_view}.log

# expect_scheduling SERVICE CLASS PRIORITY: every thread of the service has
# that scheduling class (ps: FF = SCHED_FIFO, TS = normal) and real-time
# priority ("-" for none).
expect_scheduling() {
  local service=$1 class=$2 priority=$3 pid threads
  pid=$(service_pids "$service")
  [[ -n $pid ]] || fail "no $service process"
  threads=$(ps -L -o cls=,rtprio= -p "$pid" | awk '{ print $1, $2 }' | sort | uniq -c)
  [[ $(wc -l <<< "$threads") -eq 1 && $(awk '{ print $2, $3 }' <<< "$threads") == "$class $priority" ]] ||
    fail "$service (pid $pid): expected every thread $class $priority, got: $(tr '\n' ';' <<< "$threads")"
  echo "  $service: $(awk '{ print $1 }' <<< "$threads") threads, all $class $priority"
}
check_all() {
  expect_scheduling sensor_bridge FF "$PRIORITY"
  expect_scheduling estimator FF "$PRIORITY"
  expect_scheduling classifier FF "$PRIORITY"
  expect_scheduling recorder FF $((PRIORITY - 1))
  expect_scheduling live_view TS -
}
check_all
echo "PASS: control path at SCHED_FIFO $PRIORITY, recorder at $((PRIORITY - 1)), live view not real-time"

kill_service estimator
kill_service recorder
# Their logs are appended to: serving again is a second start line in each.
deadline=$((SECONDS + 20))
until [[ $(grep -c "running:" "$WORK/launch/estimator.log") -ge 2 &&
  $(grep -c "recording to" "$WORK/launch/recorder.log") -ge 2 ]]; do
  [[ $SECONDS -lt $deadline ]] || fail "the killed estimator and recorder were not serving again within 20 s"
  sleep 0.1
done
check_all
echo "PASS: restarted services keep their scheduling"

kill -TERM "$launcher"
rc=0
wait "$launcher" || rc=$?
[[ $rc -eq 0 ]] || fail "the launcher exited $rc after SIGTERM"

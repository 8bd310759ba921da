#!/usr/bin/env bash
# The live view while a walk is replayed through the services, two devices
# at 200 Hz each (docs/live-view.md):
#   1. nobody watches (the deadline-miss baseline);
#   2. a client subscribes to everything and stops reading: the live view
#      drops its oldest frames, counts them and closes it;
#   3. Foxglove's own client and the page in headless Chromium
#      (live_clients.mjs), while the live view's CPU and memory are measured;
#   4. what the client decoded equals the recorder's MCAP field for field;
#      the stalled client cost the live view no more than 5 % of a core, and
#      the pipeline's deadline misses in each window are reported
#      (compare_recording.mjs). They are not asserted: on a shared 2-core
#      machine they follow whatever else runs (a parallel test's build),
#      while the live view's own CPU is what a stalled client could change;
#   5. the recording replayed at 4x: the live view keeps up (watch.mjs).
# Usage: run.sh BUILD_DIR WORK_DIR
source "$(dirname "$0")/../integration/lib.sh" "$1" "$2" 71
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v node > /dev/null; then
  skip_without_tool "Node.js not available, so Foxglove's client cannot run"
fi
CHROMIUM=${CHROMIUM:-$(command -v chromium || true)}
[[ -n $CHROMIUM ]] || skip_without_tool "chromium not installed (scripts/install-deps.sh), so the page cannot be tested"
for package in @foxglove/ws-protocol puppeteer-core ws @mcap/core; do
  [[ -d $here/node_modules/$package ]] || fail "npm package $package missing in $here (run scripts/install-deps.sh)"
done
[[ -f $SOURCE_DIR/services/live_view/web/dist/live-view.js ]] ||
  fail "the page is not built (services/live_view/web/dist): run scripts/install-deps.sh"
LIVE_VIEW=$BUILD_DIR/services/live_view/live_view
RECORDER=$BUILD_DIR/services/recorder/recorder
REPLAY=$BUILD_DIR/tools/gait-replay/gait-replay
QOS=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml

port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
# Small buffers, so that a client that stops reading is noticed within a second or two.
sed -i -e "s|port: 8765|port: $port|" -e "s|queue_messages: 2000|queue_messages: 200|" \
  -e "s|slow_client_timeout_s: 5|slow_client_timeout_s: 1|" -e "s|socket_buffer_kb: 256|socket_buffer_kb: 16|" \
  "$WORK/live_view.yaml"

make_walk NW:2,LW:8,SA:6,LW:6,SD:6,LW:16  # 44 s: the clients are done well before its end
start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml"
start recorder "$RECORDER" -c "$WORK/recorder.yaml" -o "$WORK/recordings"
start live_view "$LIVE_VIEW" -c "$WORK/live_view.yaml"
wait_for_log estimator "running:"
wait_for_log classifier "running:"
wait_for_log recorder "recording to"
wait_for_log live_view "serving the page"

# Readers of gait/imu: estimator, classifier, recorder, live view.
for device in right_shank left_shank; do
  start "replay_$device" "$REPLAY" "$WORK/walk.csv" --qos-file "$QOS" --domain "$DOMAIN_ID" --speed 1 \
    --device-id "$device" --wait-readers 4 --linger-s 1
done
now_ns() { date +%s%N; }
cpu_ticks() { awk '{print $14 + $15}' "/proc/$PID_live_view/stat"; }
rss_kb() { awk '/VmRSS/ {print $2}' "/proc/$PID_live_view/status"; }

cpu_percent() {  # TICKS_FROM TICKS_TO NS_FROM NS_TO: % of one core
  awk -v t="$(($2 - $1))" -v hz="$(getconf CLK_TCK)" -v ns="$(($4 - $3))" 'BEGIN { printf "%.1f", 100 * t / hz / (ns / 1e9) }'
}

sleep 4 # the services settle
t_quiet=$(now_ns) ticks_quiet=$(cpu_ticks)
sleep 6
t_stalled=$(now_ns) ticks_stalled=$(cpu_ticks)
python3 "$here/stalled_client.py" 127.0.0.1 "$port" 6 || fail "the stalled client was not accepted"
t_watched=$(now_ns) ticks_watched=$(cpu_ticks)
CHROMIUM=$CHROMIUM node "$here/live_clients.mjs" "http://127.0.0.1:$port/" "$WORK" ||
  fail "Foxglove's client or the page in Chromium saw something wrong"
t_end=$(now_ns) ticks_end=$(cpu_ticks)
rss=$(rss_kb)
cpu_quiet=$(cpu_percent "$ticks_quiet" "$ticks_stalled" "$t_quiet" "$t_stalled")
cpu_stalled=$(cpu_percent "$ticks_stalled" "$ticks_watched" "$t_stalled" "$t_watched")
cpu_watched=$(cpu_percent "$ticks_watched" "$ticks_end" "$t_watched" "$t_end")
echo "live_view at 2 devices x 200 Hz, CPU in % of one core: $cpu_quiet with no client, $cpu_stalled with a" \
  "stalled client, $cpu_watched with a Foxglove client and the page; resident memory $((rss / 1024)) MiB"
cat > "$WORK/phases.json" <<JSON
{"quiet": [$t_quiet, $t_stalled], "stalled": [$t_stalled, $t_watched], "watched": [$t_watched, $t_end],
 "seconds": [$(((t_stalled - t_quiet) / 1000000000)), $(((t_watched - t_stalled) / 1000000000)), $(((t_end - t_watched) / 1000000000))],
 "live_view_cpu_percent": [$cpu_quiet, $cpu_stalled, $cpu_watched]}
JSON
grep "closing a client" "$WORK/live_view.log" || fail "the live view did not close the stalled client"

wait "$PID_replay_right_shank" || fail "gait-replay failed"
wait "$PID_replay_left_shank" || fail "gait-replay failed"
sleep 0.5
stop recorder
recording=$(ls "$WORK"/recordings/*.mcap | head -1)
node "$here/compare_recording.mjs" "$recording" "$WORK/live.jsonl" "$WORK/phases.json" ||
  fail "the live view served something other than what was recorded, or a stalled client cost it CPU"

# Reviewing a recorded walk: its MCAP replayed at 4x through the services.
start replay_mcap "$REPLAY" "$recording" --qos-file "$QOS" --domain "$DOMAIN_ID" --speed 4 --wait-readers 3
wait_for_log replay_mcap "publishing"
node "$here/watch.mjs" "http://127.0.0.1:$port/" 6 --no-page > "$WORK/watch.log" || fail "watch.mjs failed"
cat "$WORK/watch.log"
wait "$PID_replay_mcap" || fail "gait-replay of the recording failed"
for topic in gait/imu gait/phase gait/mode; do
  rate=$(awk -v t="$topic" '$1 == t { print $2 }' "$WORK/watch.log")
  # Two devices at 200 Hz, four times faster: 1600 /s; at least 3x real time.
  [[ ${rate:-0} -ge 1200 ]] || fail "$topic at ${rate:-0} /s during the 4x replay (expected >= 1200)"
done
echo "PASS: a recording replayed at 4x reaches Foxglove's client at 4x"
stop live_view
stop estimator
stop classifier
grep "stopped:" "$WORK/live_view.log"
echo "PASS: Foxglove's client and the page see the live gait; a stalled client is dropped from and closed"

#!/usr/bin/env bash
# Replay → services → recorder, separate processes: gait-replay publishes a
# simulated walk with transitions on gait/imu as fast as the readers
# acknowledge; estimator + classifier answer; the recorder writes MCAP.
# check_recording: every sample is recorded with exactly one estimate of
# each kind, every valid estimate equals the offline batch pipeline, and the
# paper's metrics from the recording equal gait-eval's. Then gait-export
# turns the recording back into the CSV format and into a table of the
# services' answers, which gait-eval scores as it scores the models; and a
# recorder killed with SIGKILL leaves a file readable up to its last 100 ms.
source "$(dirname "$0")/lib.sh" "$1" "$2" 47
RECORDER=$BUILD_DIR/services/recorder/recorder
REPLAY=$BUILD_DIR/tools/gait-replay/gait-replay
EXPORT=$BUILD_DIR/tools/gait-export/gait-export
CHECK_RECORDING=$BUILD_DIR/tests/check_recording
QOS=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml

make_walk NW:2,LW:6,SA:6,LW:4,SD:6,LW:4
start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml"
start recorder "$RECORDER" -c "$WORK/recorder.yaml" -o "$WORK/recordings"
wait_for_log estimator "running:"
wait_for_log classifier "running:"
wait_for_log recorder "recording to"

# Three gait/imu readers: estimator, classifier, recorder.
"$REPLAY" "$WORK/walk.csv" --qos-file "$QOS" --domain "$DOMAIN_ID" --speed 0 --wait-readers 3 --linger-s 1 \
  > "$WORK/replay.log" 2>&1 || fail "gait-replay failed"
cat "$WORK/replay.log"
stop estimator
stop classifier
sleep 0.5
stop recorder
grep "stopped:" "$WORK/recorder.log"

samples=$(($(wc -l < "$WORK/walk.csv") - 1))
"$CHECK_RECORDING" --recordings "$WORK/recordings" --walk "$WORK/walk.csv" --calibration "$WORK/calibration.yaml" \
  --estimator "$MODELS/estimator.model" --classifier "$MODELS/classifier.model" --min-valid $((samples - 540)) \
  --dump-csv "$WORK/decoded.csv" || fail "the recording differs from the offline pipeline"

recording=$(ls "$WORK"/recordings/*.mcap | head -1)
"$EXPORT" "$recording" --summary | tee "$WORK/summary.txt"
grep -q "complete" "$WORK/summary.txt" || fail "the recording was not closed properly"
"$EXPORT" "$recording" --out "$WORK/exported.csv" || fail "gait-export failed"
"$BUILD_DIR/tools/gait-label/gait-label" "$WORK/exported.csv" --out "$WORK/relabelled.csv" --stair-slope-deg 30 \
  > /dev/null 2>&1 || true  # the services' inputs carry no force sensors here; labelling is tested elsewhere
[ "$(($(wc -l < "$WORK/exported.csv") - 1))" -eq "$samples" ] || fail "exported rows differ from the replayed samples"
paste -d, <(cut -d, -f2-7 "$WORK/walk.csv") <(cut -d, -f2-7 "$WORK/exported.csv") | awk -F, '
  NR > 1 { for (i = 1; i <= 6; i++) if ($i != $(i + 6)) { print "row " NR ": " $i " != " $(i + 6); bad = 1; exit } }
  END { exit bad }' || fail "exported IMU values differ from the replayed ones"
echo "PASS: gait-export gives back the replayed IMU samples exactly"

# The live session scored: the services' valid answers against the walk's truth, as the models offline.
EVAL=$BUILD_DIR/tools/gait-eval/gait-eval
"$EXPORT" "$recording" --estimates --out "$WORK/answers.csv" || fail "gait-export --estimates failed"
[ "$(($(wc -l < "$WORK/answers.csv") - 1))" -eq "$samples" ] || fail "not one row of answers per replayed sample"
"$EVAL" --recorded-estimates "$WORK/answers.csv" "$WORK/walk.csv" --figure "$WORK/live.svg" --json "$WORK/live.json" \
  > "$WORK/live.txt" || fail "gait-eval --recorded-estimates failed"
"$EVAL" --estimator "$MODELS/estimator.model" --classifier "$MODELS/classifier.model" "$WORK/walk.csv" \
  > "$WORK/batch.txt" || fail "gait-eval on the walk failed"
row() {  # FILE LABEL: the first value of a table row (steady gait)
  grep -m1 "^$2" "$1" | awk '{print $NF}'
}
live_mae=$(row "$WORK/live.txt" "Gait phase  300 ms  MAE")
batch_mae=$(row "$WORK/batch.txt" "Gait phase  300 ms  MAE")
live_n=$(row "$WORK/live.txt" "samples (estimator)")
batch_n=$(row "$WORK/batch.txt" "samples (estimator)")
echo "steady gait phase MAE: services $live_mae % over $live_n samples, models offline $batch_mae % over $batch_n"
awk -v a="$live_mae" -v b="$batch_mae" 'BEGIN { d = a - b; exit !(d < 0.05 && d > -0.05) }' ||
  fail "the services' phase MAE differs from the models' on the same walk"
[ "$live_n" -ge $((batch_n * 95 / 100)) ] || fail "fewer than 95 % of the steady samples had a valid answer"
grep -q "steady gait with both valid" "$WORK/live.txt" || fail "no coverage line"
python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['columns']; \
sys.exit(0 if c[0]['name'] == 'recorded' and c[0]['steady']['estimator']['phase_samples'] == int(sys.argv[2]) else 1)" \
  "$WORK/live.json" "$live_n" || fail "the JSON does not hold the recorded answers' scores"
grep -q "services' valid answers" "$WORK/live.svg" || fail "the figure does not draw the recorded answers"
echo "PASS: the recorded session scores as the models do offline"

# Crash safety: SIGKILL while recording at real time.
start recorder_killed "$RECORDER" -c "$WORK/recorder.yaml" -o "$WORK/killed"
wait_for_log recorder_killed "recording to"
"$REPLAY" "$WORK/walk.csv" --qos-file "$QOS" --domain "$DOMAIN_ID" --speed 1 --wait-readers 1 \
  > "$WORK/replay-killed.log" 2>&1 &
replay_pid=$!
sleep 4
kill -KILL "$PID_recorder_killed"
killed_ns=$(date +%s%N)
wait "$PID_recorder_killed" 2>/dev/null || true
kill -TERM "$replay_pid" 2>/dev/null || true
wait "$replay_pid" 2>/dev/null || true
cut_file=$(ls "$WORK"/killed/*.mcap | head -1)
"$EXPORT" "$cut_file" --summary | tee "$WORK/killed-summary.txt"
grep -q "cut:" "$WORK/killed-summary.txt" || fail "a killed recorder's file should be reported as cut"
last_ns=$(sed -n 's/.*log time [0-9]* \.\. \([0-9]*\) ns.*/\1/p' "$WORK/killed-summary.txt")
[ -n "$last_ns" ] || fail "no messages in the killed recorder's file"
lost_ms=$(((killed_ns - last_ns) / 1000000))
echo "killed recorder: last recorded message ${lost_ms} ms before SIGKILL (limit 100 ms)"
[ "$lost_ms" -le 100 ] || fail "the killed recorder lost ${lost_ms} ms of data"
"$EXPORT" "$cut_file" --out "$WORK/from-cut.csv" > /dev/null || fail "gait-export refused the cut file"

# Bad input: one line naming the file or option, exit code 2.
expect_exit2() {  # TEXT COMMAND...
  local text=$1
  shift
  local rc=0
  "$@" > "$WORK/bad.out" 2> "$WORK/bad.err" || rc=$?
  [ "$rc" -eq 2 ] && [ "$(wc -l < "$WORK/bad.err")" -eq 1 ] && grep -qF -- "$text" "$WORK/bad.err" ||
    fail "$* exited $rc with '$(cat "$WORK/bad.err")', expected 2 and '$text'"
  echo "PASS: $(cat "$WORK/bad.err")"
}
expect_exit2 "walk.csv: not an MCAP file (bad magic)" "$EXPORT" "$WORK/walk.csv" --summary
expect_exit2 "walk.csv:1: not a table of recorded estimates" "$EVAL" --recorded-estimates "$WORK/walk.csv" \
  "$WORK/walk.csv"
expect_exit2 "--side: must be left or right, got 'up'" "$EXPORT" "$recording" --out "$WORK/x.csv" --side up
expect_exit2 "absent.csv: recording not found" "$REPLAY" "$WORK/absent.csv" --qos-file "$QOS"
expect_exit2 "--speed must be >= 0" "$REPLAY" "$WORK/walk.csv" --qos-file "$QOS" --speed -1
cp "$recording" "$WORK/corrupt.mcap"
# One byte of a message in a chunk in the middle of the file (device ids only occur in messages).
offsets=($(grep -obUa "right_shank" "$WORK/corrupt.mcap" | cut -d: -f1))
printf 'X' | dd of="$WORK/corrupt.mcap" bs=1 seek="${offsets[$((${#offsets[@]} / 2))]}" conv=notrunc status=none
expect_exit2 "corrupt.mcap: chunk at byte" "$EXPORT" "$WORK/corrupt.mcap" --summary

# An unwritable output folder is a logged error and a FAULT status, not a crash.
start recorder_unwritable "$RECORDER" -c "$WORK/recorder.yaml" -o "$WORK/walk.csv/recordings"
wait_for_log recorder_unwritable "cannot create the output folder: Not a directory"
sleep 1
kill -0 "$PID_recorder_unwritable" 2> /dev/null || fail "the recorder died on an unwritable folder"
stop recorder_unwritable
echo "PASS: an unwritable folder is reported, the recorder keeps running and stops cleanly"
echo "PASSED"

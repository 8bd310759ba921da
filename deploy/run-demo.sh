#!/usr/bin/env bash
# The README's main job: a simulated walk through the whole DDS pipeline on
# this host. gait-mcu-sim plays the prosthesis MCU on a pseudo-terminal →
# sensor_bridge → estimator + classifier → downlink back to the "MCU", which
# prints what it receives next to the simulator's truth; the recorder writes
# every topic to an MCAP file that opens in Foxglove; the live view serves the
# walk as it happens (http://127.0.0.1:8765/, or Foxglove at ws://127.0.0.1:8765).
#
#   deploy/run-demo.sh [BUILD_DIR] [--insecure] [--estimator-model FILE] [--classifier-model FILE]
#                      [--live-view-port PORT]
#
#   BUILD_DIR                default build/release
#   --insecure               without DDS Security
#   --estimator-model FILE   your own models instead of models/sim/ (gait-train)
#   --classifier-model FILE
#   --live-view-port PORT    the live view's port (default 8765; 0: none)
#
# The services run with DDS Security (docs/security.md): throwaway identities
# for this run are made first, in the run's folder. --insecure runs them
# without, as during development.
#
# The estimator calibrates online from the subject's first 10 s of level
# walking, as on a fitted prosthesis; everything before that is "invalid".
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/.." && pwd)
secure=true
build_dir=$SOURCE_DIR/build/release
model_args=()
live_view_port=8765
while [[ $# -gt 0 ]]; do
  case $1 in
    --insecure) secure=false; shift ;;
    --estimator-model | --classifier-model)
      [[ -n ${2:-} ]] || { echo "run-demo.sh: $1 needs a model file" >&2; exit 2; }
      model_args+=("$1" "$2")
      shift 2
      ;;
    --live-view-port)
      [[ ${2:-} =~ ^[0-9]+$ && $2 -le 65535 ]] || { echo "run-demo.sh: --live-view-port needs a port 0-65535" >&2; exit 2; }
      live_view_port=$2
      shift 2
      ;;
    -h | --help)
      sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
      exit 0
      ;;
    -*)
      echo "run-demo.sh: unknown option '$1' (--help lists them)" >&2
      exit 2
      ;;
    *) build_dir=$1; shift ;;
  esac
done
[[ -d $build_dir ]] || { echo "run-demo.sh: $build_dir: no such build folder (build first, or give BUILD_DIR)" >&2; exit 2; }
BUILD_DIR=$(cd "$build_dir" && pwd)
RUN=$(mktemp -d /tmp/gaitdds-demo.XXXXXX)
DOMAIN_ID=${GAITDDS_DEMO_DOMAIN:-17}

"$SOURCE_DIR/deploy/copy-configs.sh" "$RUN" "$DOMAIN_ID" "${model_args[@]}"
sed -i "s|online_walking_s: 20|online_walking_s: 10|" "$RUN/estimator.yaml"
security=()
if $secure; then
  "$SOURCE_DIR/deploy/security/make-identities.sh" "$RUN/identities" --days 1 > "$RUN/identities.log"
  security=(--security-dir "$RUN/identities" --participant-profile gaitdds_participant_secure)
fi

pids=()
cleanup() {
  kill -TERM "${pids[@]}" 2>/dev/null || true
  wait 2>/dev/null || true
}
trap cleanup EXIT
"$BUILD_DIR/services/estimator/estimator" -c "$RUN/estimator.yaml" "${security[@]}" --calibration-file "$RUN/calibration.yaml" \
  > "$RUN/estimator.log" 2>&1 &
pids+=($!)
"$BUILD_DIR/services/classifier/classifier" -c "$RUN/classifier.yaml" "${security[@]}" > "$RUN/classifier.log" 2>&1 &
pids+=($!)
"$BUILD_DIR/services/sensor_bridge/sensor_bridge" -c "$RUN/sensor_bridge.yaml" "${security[@]}" --serial-device "$RUN/mcu" \
  > "$RUN/sensor_bridge.log" 2>&1 &
pids+=($!)
"$BUILD_DIR/services/recorder/recorder" -c "$RUN/recorder.yaml" "${security[@]}" > "$RUN/recorder.log" 2>&1 &
pids+=($!)
if [[ $live_view_port -ne 0 ]]; then
  "$BUILD_DIR/services/live_view/live_view" -c "$RUN/live_view.yaml" "${security[@]}" --port "$live_view_port" \
    > "$RUN/live_view.log" 2>&1 &
  pids+=($!)
fi

echo "gaitdds demo: estimator, classifier, sensor_bridge and recorder running as separate processes on DDS domain"
echo "$DOMAIN_ID (logs in $RUN); gait-mcu-sim plays the MCU on a pseudo-terminal at 200 Hz."
if [[ $live_view_port -ne 0 ]]; then
  echo "Watch it live: open http://127.0.0.1:$live_view_port/ in a browser, or connect Foxglove to"
  echo "ws://127.0.0.1:$live_view_port (docs/live-view.md)."
fi
if $secure; then
  echo "DDS Security on: each service authenticates with its own identity (made for this run in $RUN/identities),"
  echo "may publish only its own topics, and every sample is encrypted (docs/security.md)."
else
  echo "DDS Security OFF (--insecure): any program on this network could read and forge the gait data."
fi
echo
"$BUILD_DIR/tools/gait-mcu-sim/gait-mcu-sim" --pty "$RUN/mcu" --scenario demo --start-delay-s 1.5 --print-every-s 2 \
  --downlink-log "$RUN/downlink.csv"
cleanup
trap - EXIT
echo
echo "what the services said last (gait/status, also in the logs):"
for service in sensor_bridge estimator classifier recorder live_view; do
  [[ -f $RUN/$service.log ]] || continue
  grep "status:" "$RUN/$service.log" | tail -n 1 | sed "s|^[0-9-]* [0-9:.]* ||"
done
grep -h "calibration complete\|normalisation from" "$RUN"/*.log | sed "s|^[0-9-]* [0-9:.]* ||"
echo
echo "the recording (open it in Foxglove; docs/recorder.md):"
"$BUILD_DIR/tools/gait-export/gait-export" --summary "$RUN"/recordings/*.mcap

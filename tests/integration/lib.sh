# Shared by the integration tests: a private copy of the shipped configuration
# (own DDS domain, own pty, own calibration file) and process management.
# Usage: source lib.sh BUILD_DIR WORK_DIR DOMAIN_ID
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/skip.sh"

BUILD_DIR=$(cd "$1" && pwd)
WORK=$2
DOMAIN_ID=$3
SOURCE_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
rm -rf "$WORK"
mkdir -p "$WORK"

ESTIMATOR=$BUILD_DIR/services/estimator/estimator
CLASSIFIER=$BUILD_DIR/services/classifier/classifier
BRIDGE=$BUILD_DIR/services/sensor_bridge/sensor_bridge
MCU_SIM=$BUILD_DIR/tools/gait-mcu-sim/gait-mcu-sim
GAIT_SIM=$BUILD_DIR/tools/gait-sim/gait-sim
GAIT_CALIBRATE=$BUILD_DIR/tools/gait-calibrate/gait-calibrate
CHECK_DOWNLINK=$BUILD_DIR/tests/check_downlink
MODELS=$SOURCE_DIR/models/sim

# deploy/config with absolute paths and this test's domain.
"$SOURCE_DIR/deploy/copy-configs.sh" "$WORK" "$DOMAIN_ID"

PIDS=()
cleanup() {
  for pid in "${PIDS[@]}"; do
    kill -TERM "$pid" 2>/dev/null || true
  done
  wait 2>/dev/null || true
}
trap cleanup EXIT

fail() {
  echo "FAILED: $*" >&2
  for log in "$WORK"/*.log; do
    echo "---- $log (last 15 lines)" >&2
    tail -n 15 "$log" >&2
  done
  exit 1
}

# start NAME COMMAND...: runs it in the background, logging to $WORK/NAME.log;
# the pid lands in PID_<NAME>.
start() {
  local name=$1
  shift
  "$@" > "$WORK/$name.log" 2>&1 &
  local pid=$!
  PIDS+=("$pid")
  printf -v "PID_$name" '%s' "$pid"
}

# wait_for_log NAME TEXT [SECONDS]
wait_for_log() {
  local deadline=$((SECONDS + ${3:-20}))
  until grep -q -- "$2" "$WORK/$1.log" 2>/dev/null; do
    [[ $SECONDS -lt $deadline ]] || fail "$1 did not log '$2'"
    sleep 0.1
  done
}

# stop NAME: SIGTERM, and the service must exit 0 (clean shutdown).
stop() {
  local pid_var="PID_$1"
  local pid=${!pid_var}
  kill -TERM "$pid"
  local rc=0
  wait "$pid" || rc=$?
  [[ $rc -eq 0 ]] || fail "$1 exited with $rc after SIGTERM"
}

# The estimator (with this test's calibration file) and the classifier, running.
start_estimator_and_classifier() {
  start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
  start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml"
  wait_for_log estimator "running:"
  wait_for_log classifier "running:"
}

start_services() {  # [extra estimator args...]
  start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml" "$@"
  start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml"
  start bridge "$BRIDGE" -c "$WORK/sensor_bridge.yaml" --serial-device "$WORK/mcu"
  wait_for_log estimator "running:"
  wait_for_log classifier "running:"
  wait_for_log bridge "link:"
}

# wait_until_serving SECONDS LOG...: each service log (a launcher's --log-dir)
# says the service is serving, within SECONDS each.
wait_until_serving() {
  local seconds=$1 log deadline
  shift
  for log in "$@"; do
    deadline=$((SECONDS + seconds))
    until grep -q "running:\|link:\|recording\|serving the page" "$log" 2> /dev/null; do
      [[ $SECONDS -lt $deadline ]] || fail "$(basename "$log" .log) did not start under the launcher"
      sleep 0.1
    done
  done
}
# service_pids NAME: the pids of the service's processes started from this
# run's YAML (none: empty). The pattern starts at the first word of the command
# line, so that another pgrep looking for the same service, whose own command
# line holds the pattern, is never taken for it.
service_pids() {
  pgrep -f "^[^ ]*services/$1/$1 -c $WORK/$1.yaml" || true
}
# kill_service NAME: SIGKILL its process.
kill_service() {
  local pid
  pid=$(service_pids "$1")
  [[ -n $pid ]] || fail "no $1 process"
  kill -KILL "$pid"
}

# A simulated walk and its offline calibration. Start it standing (NW:2), as
# a subject does: the default models, trained only on walks that start
# standing, are far off on a recording that starts mid-stride (phase MAE 9 %
# instead of 1.6 % on the same walk; see the closing note of issue 6).
make_walk() {  # SEQUENCE
  "$GAIT_SIM" --out "$WORK/walk.csv" --sequence "$1" --seed 11 --stride-s 1.08 --angle-scale 1.03 > /dev/null
  "$GAIT_CALIBRATE" "$WORK/walk.csv" --model "$MODELS/estimator.model" --device-id right_shank \
    -o "$WORK/calibration.yaml" > /dev/null
}

# check_against_batch BRIDGE_CONFIG LEADING_SAMPLES: every sample in
# uplink.csv answered once in downlink.csv; all valid except the first
# LEADING_SAMPLES (standing at the start, window filling) and a few
# superseded under VM jitter; every valid answer = the offline pipeline.
check_against_batch() {
  local sent=$(($(wc -l < "$WORK/uplink.csv") - 1))
  "$CHECK_DOWNLINK" --uplink-log "$WORK/uplink.csv" --downlink-log "$WORK/downlink.csv" \
    --bridge-config "$1" --calibration "$WORK/calibration.yaml" \
    --estimator "$MODELS/estimator.model" --classifier "$MODELS/classifier.model" \
    --min-valid $((sent - $2 - sent / 200)) || fail "the downlink differs from the offline pipeline"
}

# downlink_outage DOWNLINK_CSV [N [MIN_MS [AFTER_MS]]] → "LAST_VALID
# FIRST_INVALID NEXT_VALID" in ms of the receive clock (CLOCK_MONOTONIC): the
# Nth (default first) stretch of more than MIN_MS (default 100) between two
# valid answers once walking (200 valid answers in; the standing start has
# gaps) that begins at AFTER_MS (monotonic_ms before a fault) or later, the
# first frame after its start that says invalid, and the valid answer that
# ends it (-1: never valid again).
monotonic_ns() { python3 -c 'import time; print(time.monotonic_ns())'; }
# run_stretches SECONDS APPLY NAME:ARG[:ARG...]...: for each stretch, APPLY ARG...,
# wait SECONDS, and add "--window NAME:FROM_NS:TO_NS" (CLOCK_MONOTONIC) to
# STRETCH_WINDOWS, the arguments of downlink_timeliness.py.
run_stretches() {
  local seconds=$1 apply=$2 stretch mark now parts
  shift 2
  STRETCH_WINDOWS=()
  mark=$(monotonic_ns)
  for stretch in "$@"; do
    IFS=: read -ra parts <<< "$stretch"
    "$apply" "${parts[@]:1}"
    sleep "$seconds"
    now=$(monotonic_ns)
    STRETCH_WINDOWS+=(--window "${parts[0]}:$mark:$now")
    mark=$now
  done
}
# walk_in_stretches SECONDS APPLY NAME:ARG[:ARG...]...: the two-host
# deployment (use_two_hosts or use_two_hosts_over_delay_link, then make_walk)
# through the walk, the MCU logging what it sent and got; after start-up,
# 2 s standing and 4 s walking, run_stretches; then the timeliness of every
# stretch in $WORK/timeliness.txt, failing on a valid answer older than the
# bridge's 30 ms by its stamp.
walk_in_stretches() {
  start companion ip netns exec "$NS_COMPANION" "$LAUNCH" companion --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
    --log-dir "$WORK/companion-logs" --calibration-file "$WORK/calibration.yaml" --no-live-view
  start bridge ip netns exec "$NS_BRIDGE" "$LAUNCH" bridge --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
    --log-dir "$WORK/bridge-logs" --serial-device "$WORK/mcu"
  start mcu_sim ip netns exec "$NS_BRIDGE" "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" \
    --start-delay-s 3 --linger-s 0.5 --print-every-s 0 --uplink-log "$WORK/uplink.csv" \
    --downlink-log "$WORK/downlink.csv"
  sleep 9
  run_stretches "$@"
  wait "$PID_mcu_sim" || fail "gait-mcu-sim failed"
  stop bridge
  stop companion
  python3 "$SOURCE_DIR/tests/integration/downlink_timeliness.py" "$WORK/uplink.csv" "$WORK/downlink.csv" \
    "${STRETCH_WINDOWS[@]}" --max-bridge-age-ms 30 | tee "$WORK/timeliness.txt" ||
    fail "a valid answer was stale at the MCU"
}
# expect_valid_share STRETCH MIN_PERCENT WHY: at least that share of the
# stretch's samples answered valid (walk_in_stretches' timeliness.txt).
expect_valid_share() {
  local share
  share=$(awk -v w="$1" '$1 == w { gsub(/[(]/, "", $4); print $4 }' "$WORK/timeliness.txt")
  awk -v s="$share" -v min="$2" 'BEGIN { exit !(s >= min) }' || fail "only $share % valid $3 ($1)"
}
monotonic_ms() { python3 -c 'import time; print(time.monotonic_ns() / 1e6)'; }
downlink_outage() {
  awk -F, -v wanted="${2:-1}" -v min_ms="${3:-100}" -v after_ms="${4:-0}" '
    NR > 1 {
      t = $1 / 1e6
      if ($3 == 1) {
        if (!found && valid > 200 && prev >= after_ms - 50 && t - prev > min_ms && ++seen == wanted) {
          found = 1; start = prev; flagged = inv; resumed = t
        }
        prev = t; inv = -1; valid++
      } else if (inv < 0) { inv = t }
    }
    END {
      if (!found) { start = prev; flagged = inv; resumed = -1 }
      printf "%.3f %.3f %.3f\n", start, flagged, resumed
    }' "$1"
}

# use_two_hosts NAME: the two-host deployment of deploy/lib/two_hosts.sh
# (namespaces gaitdds-NAME-PID-bridge / -companion), torn down on exit; sets
# LAUNCH. Without root for `ip netns` the test skips (77).
use_two_hosts() {
  require_network_namespaces
  source "$SOURCE_DIR/deploy/lib/two_hosts.sh"
  trap 'cleanup; two_hosts_down' EXIT
  two_hosts_up "gaitdds-$1-$$"
  LAUNCH=$SOURCE_DIR/deploy/launch.sh
}

# use_two_hosts_over_delay_link NAME: as use_two_hosts, but the hosts are
# joined by tests/integration/delay_link (devices dl-bridge and dl-companion,
# 10.77.0.1 and 10.77.0.2) instead of a veth pair, which set_link changes.
use_two_hosts_over_delay_link() {
  require_network_namespaces
  [[ -c /dev/net/tun ]] || skip_without_tool "the delay link needs TUN devices (/dev/net/tun)"
  source "$SOURCE_DIR/deploy/lib/two_hosts.sh"
  trap 'cleanup; two_hosts_down' EXIT
  two_hosts_namespaces "gaitdds-$1-$$"
  local devices=("dl$$b" "dl$$c") names=(dl-bridge dl-companion) addresses=(10.77.0.1 10.77.0.2)
  local namespaces=("$NS_BRIDGE" "$NS_COMPANION")
  mkfifo "$WORK/link-settings"
  "$BUILD_DIR/tests/delay_link" --devices "${devices[@]}" < "$WORK/link-settings" > "$WORK/delay_link.log" 2>&1 &
  PID_delay_link=$!
  PIDS+=("$PID_delay_link")
  exec {LINK_SETTINGS_FD}> "$WORK/link-settings"
  wait_for_log delay_link "ready"
  local i
  for i in 0 1; do
    ip link set "${devices[i]}" netns "${namespaces[i]}"
    ip -n "${namespaces[i]}" link set "${devices[i]}" name "${names[i]}"
    ip -n "${namespaces[i]}" addr add "${addresses[i]}" peer "${addresses[1 - i]}" dev "${names[i]}"
    ip -n "${namespaces[i]}" link set lo up
    ip -n "${namespaces[i]}" link set "${names[i]}" up multicast on
    ip -n "${namespaces[i]}" route add 224.0.0.0/4 dev "${names[i]}"
  done
  LAUNCH=$SOURCE_DIR/deploy/launch.sh
}
# set_link DELAY_MS JITTER_MS LOSS_PERCENT: each packet on the delay link from
# now on is held DELAY_MS plus a uniform draw in [0, JITTER_MS], or dropped.
set_link() {
  echo "$1 $2 $3" >&"$LINK_SETTINGS_FD"
}

require_network_namespaces() {
  if ! command -v ip > /dev/null; then
    skip_without_tool "network namespaces need the ip command (apt install iproute2)"
  fi
  if [[ $(id -u) -ne 0 ]]; then
    skip_without_tool "network namespaces need root (ip netns add), and this runs as $(id -un)"
  fi
  local probe_error
  if ! probe_error=$(ip netns add "gaitdds-probe-$$" 2>&1); then
    skip_without_tool "cannot create a network namespace: ${probe_error:-ip netns add failed}"
  fi
  ip netns del "gaitdds-probe-$$"
}

# Counting a gait-mcu-sim downlink log (DOWNLINK_CSV) in the security tests.
# forged_valid: valid frames carrying the forgers' values (phase 50 %, slope +30°).
forged_valid() {
  awk -F, 'NR > 1 && $3 == 1 && $7 > 29.9 && $7 < 30.1 && $6 > 49.9 && $6 < 50.1 { n++ } END { print n + 0 }' "$1"
}
# untrusted_frames: frames with the "publisher lost or duplicated" bit.
untrusted_frames() {
  awk -F, 'NR > 1 && int($4 / 8) % 2 == 1 { n++ } END { print n + 0 }' "$1"
}
valid_frames() {
  awk -F, 'NR > 1 && $3 == 1 { n++ } END { print n + 0 }' "$1"
}

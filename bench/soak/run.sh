#!/usr/bin/env bash
# The whole two-host deployment for a long time with faults on a schedule
# (docs/reliability.md, "Soak: the whole deployment with faults on a schedule"):
#
#   bench/soak/run.sh [--minutes M] [--fault-every-s S] [--build-dir DIR] [--work DIR]
#
# Two network namespaces (bridge computer, companion computer), each role
# under deploy/launch.sh; gait-mcu-sim streams two devices at 200 Hz over a
# pseudo-terminal; the recorder rotates its files every minute onto a 1 GiB
# tmpfs. Every S seconds (default 60) the next fault of this cycle:
#   kill -9 estimator, kill -9 classifier, kill -9 recorder, kill -9 sensor_bridge,
#   link cut 2 s, MCU reset (gait-mcu-sim restarts: new link, seq from 0, walk from standing),
#   corrupted frames (an MCU session of 3 s with every 2nd frame corrupted and garbage before
#   every 3rd, then a reset), disk full for 10 s (the recorder's tmpfs filled, then freed).
# Then bench/soak/check_soak.py checks, with each fault's window named:
#   - every IMU sample of device 0 the MCU sent outside the fault windows got an answer, valid
#     (>= 99 %: at mode changes the services say "invalid: low confidence" when unsure) or
#     invalid with its reason, and no valid answer was older than 30 ms by the bridge's stamp;
#   - every such sample is in the recordings, and every file is readable;
#   - the resident memory of each service process that ran 3 minutes or more is flat
#     within 5 % from its first minute to its end (its slope is printed), and it has no more
#     open file descriptors or threads at its end than at most in its first 3 minutes.
# Exit 0 if all hold, 1 if not; everything in WORK (report.txt). Needs root (ip netns, mount).
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/../.." && pwd)
BUILD_DIR=$SOURCE_DIR/build/release
MINUTES=60
FAULT_EVERY_S=60
WORK=${TMPDIR:-/tmp}/gaitdds-soak
usage() {
  echo "usage: $0 [--minutes M] [--fault-every-s S] [--build-dir DIR] [--work DIR]" >&2
  exit 2
}
while [[ $# -gt 0 ]]; do
  case $1 in
    --minutes) MINUTES=$2; shift 2 ;;
    --fault-every-s) FAULT_EVERY_S=$2; shift 2 ;;
    --build-dir) BUILD_DIR=$(cd "$2" && pwd); shift 2 ;;
    --work) WORK=$2; shift 2 ;;
    *) usage ;;
  esac
done
[[ $MINUTES =~ ^[0-9]+$ && $MINUTES -ge 2 ]] || { echo "run.sh: --minutes must be a whole number >= 2" >&2; exit 2; }
# The longest fault, a full disk, is over 13 s after it starts (10 s full, 3 s to a new file).
[[ $FAULT_EVERY_S =~ ^[0-9]+$ && $FAULT_EVERY_S -ge 12 ]] ||
  { echo "run.sh: --fault-every-s must be a whole number >= 12" >&2; exit 2; }

# The integration tests' helpers: a private configuration copy (domain 39),
# start/stop/fail, the two namespaces.
source "$SOURCE_DIR/tests/integration/lib.sh" "$BUILD_DIR" "$WORK" 39
use_two_hosts soak
mkdir -p "$WORK/recordings"
mount -t tmpfs -o size=1g gaitdds-soak "$WORK/recordings" ||
  { echo "run.sh: cannot mount a tmpfs for the recordings (needs root)" >&2; exit 2; }
trap 'cleanup; two_hosts_down; umount "$WORK/recordings" 2> /dev/null || true' EXIT

# Two devices; the recorder rotating every minute.
sed -i '/^devices:/a\  - index: 1\n    device_id: left_shank\n    mounting: {anterior: +x, proximal: +y, right: +z}\n    acc_range_g: 16\n    gyro_range_dps: 2000' \
  "$WORK/sensor_bridge.yaml"
sed -i 's#^  rotate_after_s: .*#  rotate_after_s: 60#' "$WORK/recorder.yaml"
# A walk of S seconds: standing 2 s, then level walking with a flight of stairs up and down every minute.
make_session_walk() {  # OUT SECONDS
  local sequence="NW:2" left=$(($2 - 2)) k=0 mode seconds
  local -a pattern=(LW:30 SA:10 LW:10 SD:10)
  while ((left >= 2)); do
    IFS=: read -r mode seconds <<< "${pattern[$((k % ${#pattern[@]}))]}"
    ((seconds <= left)) || seconds=$left
    sequence+=",$mode:$seconds"
    left=$((left - seconds))
    k=$((k + 1))
  done
  "$GAIT_SIM" --out "$1" --sequence "$sequence" --seed "$((11 + session))" --stride-s 1.08 > /dev/null
}
session=0
make_session_walk "$WORK/walk.csv" 120
"$GAIT_CALIBRATE" "$WORK/walk.csv" --model "$MODELS/estimator.model" --device-id right_shank \
  -o "$WORK/one-device.yaml" > /dev/null
{
  cat "$WORK/one-device.yaml"
  sed -n '/^  - device_id:/,$p' "$WORK/one-device.yaml" | sed 's/device_id: right_shank/device_id: left_shank/'
} > "$WORK/calibration.yaml"

start companion ip netns exec "$NS_COMPANION" "$LAUNCH" companion --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/companion-logs" --calibration-file "$WORK/calibration.yaml" --no-live-view
start bridge ip netns exec "$NS_BRIDGE" "$LAUNCH" bridge --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
  --log-dir "$WORK/bridge-logs" --serial-device "$WORK/mcu"

# Each MCU session streams a walk that ends when the next reset is due, then
# exits (its logs complete); the next session is the MCU after its reset.
start_mcu() {  # SECONDS [FAULT OPTIONS...]
  session=$((session + 1))
  make_session_walk "$WORK/walk-$session.csv" "$1"
  shift
  start "mcu$session" ip netns exec "$NS_BRIDGE" "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk-$session.csv" \
    --devices 2 --start-delay-s 0.5 --linger-s 0 --print-every-s 0 "$@" \
    --uplink-log "$WORK/uplink-$session.csv" --downlink-log "$WORK/downlink-$session.csv"
}
wait_mcu() {
  local pid_var="PID_mcu$session"
  wait "${!pid_var}" || fail "gait-mcu-sim session $session failed"
}
# Windows: NAME FROM_NS TO_NS (CLOCK_MONOTONIC), the samples a fault may cost.
windows=$WORK/windows.txt
: > "$windows"
mark_window() {  # NAME FROM_NS SECONDS_AFTER_NOW
  echo "$1 $2 $(($(monotonic_ns) + $3 * 1000000000))" >> "$windows"
}

# Resident memory (KiB), open file descriptors and threads of every service process every 10 s.
(
  while true; do
    now=$(monotonic_ns)
    for s in sensor_bridge estimator classifier recorder; do
      for pid in $(service_pids "$s"); do
        read -r rss threads < <(awk '/^VmRSS:/ { r = $2 } /^Threads:/ { t = $2 } END { print r, t }' \
          "/proc/$pid/status" 2> /dev/null || true)
        fds=$(find "/proc/$pid/fd" -mindepth 1 -maxdepth 1 2> /dev/null | wc -l)
        [[ -n $rss && -n $threads ]] && echo "$now,$s,$pid,$rss,$fds,$threads"
      done
    done
    sleep 10
  done
) > "$WORK/processes.csv" &
PIDS+=("$!")

wait_until_serving 30 "$WORK"/companion-logs/{estimator,classifier,recorder}.log "$WORK/bridge-logs/sensor_bridge.log"
started_ns=$(monotonic_ns)
end_ns=$((started_ns + MINUTES * 60 * 1000000000))
faults=(kill_estimator kill_classifier kill_recorder kill_sensor_bridge link_cut mcu_reset corrupted_frames disk_full)
# Fault F at (F + 1) x S + 5 s: off the minute, where the first session changes mode. A fault is
# injected only if the run goes on for 15 s after it: every fault's window is over by then.
fault_ns() { echo $((started_ns + (($1 + 1) * FAULT_EVERY_S + 5) * 1000000000)); }
TAIL_NS=$((15 * 1000000000))
# Seconds from now until the MCU's next reset (or the end of the run).
until_next_reset_s() {
  local f=$1 at
  while at=$(fault_ns "$f"); ((at + TAIL_NS < end_ns)); do
    case ${faults[$((f % ${#faults[@]}))]} in mcu_reset | corrupted_frames) break ;; esac
    f=$((f + 1))
  done
  ((at + TAIL_NS < end_ns)) || at=$end_ns
  echo $(((at - $(monotonic_ns)) / 1000000000))
}
start_mcu "$(until_next_reset_s 0)"
mark_window start "$started_ns" 8  # the link opening, 2 s standing, the windows filling
fault=0
echo "soak: $MINUTES min, a fault every $FAULT_EVERY_S s: ${faults[*]}"
while true; do
  next_ns=$(fault_ns "$fault")
  ((next_ns + TAIL_NS < end_ns)) || break
  sleep "$(awk -v d=$((next_ns - $(monotonic_ns))) 'BEGIN { print (d > 0 ? d / 1e9 : 0) }')"
  name=${faults[$((fault % ${#faults[@]}))]}
  # A window opens 300 ms before its fault: the samples sent just before it
  # may still be in a bundle (50 ms) or in the recorder's unflushed chunk
  # (50 ms) when the fault strikes, and the VM adds its scheduling delays.
  from=$(($(monotonic_ns) - 300000000))
  case $name in
    kill_*) kill_service "${name#kill_}"; mark_window "$name" "$from" 5 ;;
    link_cut) cut_link; sleep 2; restore_link; mark_window "$name" "$from" 3 ;;
    mcu_reset) wait_mcu; start_mcu "$(until_next_reset_s $((fault + 1)))"; mark_window "$name" "$from" 8 ;;
    corrupted_frames)
      wait_mcu
      start_mcu 3 --corrupt-every 2 --garbage-every 3
      wait_mcu
      start_mcu "$(until_next_reset_s $((fault + 1)))"
      mark_window "$name" "$from" 8
      ;;
    disk_full)
      fallocate -l "$(df --output=avail -B1 "$WORK/recordings" | tail -n 1)" "$WORK/recordings/filler" 2> /dev/null ||
        true
      sleep 10
      rm -f "$WORK/recordings/filler"
      mark_window "$name" "$from" 3  # the recorder retries a new file every 2 s
      ;;
  esac
  echo "$(date +%T) fault $((fault + 1)): $name"
  fault=$((fault + 1))
done
wait_mcu
stop bridge
stop companion
realtime_minus_monotonic_ns=$(python3 -c 'import time; print(time.time_ns() - time.monotonic_ns())')

shopt -s nullglob
recordings=("$WORK"/recordings/*.mcap)
"$BUILD_DIR/bench/gait-recorded-samples" "${recordings[@]}" > "$WORK/recorded.csv" 2> "$WORK/recordings.txt" ||
  echo "gait-recorded-samples: some file could not be read (recordings.txt)"
mkdir -p "$WORK/recordings-kept"
cp "${recordings[@]}" "$WORK/recordings-kept/"
args=()
for ((k = 1; k <= session; k++)); do args+=(--session "$WORK/uplink-$k.csv:$WORK/downlink-$k.csv"); done
python3 "$SOURCE_DIR/bench/soak/check_soak.py" "${args[@]}" --windows "$windows" --recorded "$WORK/recorded.csv" \
  --recordings-summary "$WORK/recordings.txt" --realtime-minus-monotonic-ns "$realtime_minus_monotonic_ns" \
  --processes "$WORK/processes.csv" --device-id right_shank | tee "$WORK/report.txt"

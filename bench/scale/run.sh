#!/usr/bin/env bash
# One sensor bridge, one estimator and one classifier serving N devices at
# 200 Hz each (docs/reliability.md, "Many devices"):
#
#   bench/scale/run.sh [--build-dir DIR] [--devices "1 8 16 32 64 128"] [--seconds S]
#                      [--realtime-priority P] [--batch-topics] [--work DIR]
#
# Per N: gait-mcu-sim --devices N streams the same walk for device indexes
# 0..N-1 over UDP to a bridge configured with those N devices; after the
# standing start and the window filling, for S seconds: the services' deadline
# misses and the bridge's sequence gaps (each a run of samples the MCU sent that
# never reached it; gait/status), the valid answers' age at the bridge (median, p99;
# the age_us of the downlink frames of device 0, which the simulated MCU logs),
# device 0's valid answers per sample sent (200 Hz), each service's CPU (share of
# one core over the window) and resident memory at the end. One table row per N.
# --batch-topics: the bridge publishes gait/imu_batch (batch_topics: true), and
# the estimator and the classifier answer in batches (docs/topics.md#batches).
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/../.." && pwd)
BUILD_DIR=$SOURCE_DIR/build/release
DEVICE_COUNTS="1 8 16 32 64 128"
SECONDS_TO_RUN=20
REALTIME=()
BATCH_TOPICS=false
WORK=${TMPDIR:-/tmp}/gaitdds-scale
while [[ $# -gt 0 ]]; do
  case $1 in
    --build-dir) BUILD_DIR=$(cd "$2" && pwd); shift 2 ;;
    --devices) DEVICE_COUNTS=$2; shift 2 ;;
    --seconds) SECONDS_TO_RUN=$2; shift 2 ;;
    --realtime-priority) REALTIME=(chrt -f "$2"); shift 2 ;;
    --batch-topics) BATCH_TOPICS=true; shift ;;
    --work) WORK=$2; shift 2 ;;
    *) echo "usage: $0 [--build-dir DIR] [--devices \"1 8 ...\"] [--seconds S] [--realtime-priority P] [--batch-topics] [--work DIR]" >&2; exit 2 ;;
  esac
done
[[ $SECONDS_TO_RUN =~ ^[0-9]+$ && $SECONDS_TO_RUN -ge 5 ]] || { echo "run.sh: --seconds must be an integer >= 5" >&2; exit 2; }
for n in $DEVICE_COUNTS; do
  [[ $n =~ ^[0-9]+$ && $n -ge 1 && $n -le 256 ]] || { echo "run.sh: --devices: $n is not 1..256" >&2; exit 2; }
done
rm -rf "$WORK"
mkdir -p "$WORK"
DOMAIN=79
"$SOURCE_DIR/deploy/copy-configs.sh" "$WORK" "$DOMAIN"
PROFILES=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml

source "$SOURCE_DIR/bench/lib/processes.sh"
trap stop_all EXIT
start() {  # NAME COMMAND...
  local name=$1
  shift
  run_logged "$name" "${REALTIME[@]}" "$@"
}
cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }
rss_mib() { awk '/^VmRSS:/ { printf "%.0f", $2 / 1024 }' "/proc/$1/status"; }

# The walk: 2 s standing, then walking for the rest; one calibration, used for every device.
walk_s=$((SECONDS_TO_RUN + 8))
"$BUILD_DIR/tools/gait-sim/gait-sim" --out "$WORK/walk.csv" --seed 11 --stride-s 1.08 --sequence "NW:2,LW:$walk_s" > /dev/null
"$BUILD_DIR/tools/gait-calibrate/gait-calibrate" "$WORK/walk.csv" --model "$SOURCE_DIR/models/sim/estimator.model" \
  --device-id dev000 -o "$WORK/one-device.yaml" > /dev/null

device_id() { printf 'dev%03d' "$1"; }
configure() {  # N: sensor_bridge.yaml and calibration.yaml for N devices
  local n=$1 k
  sed -n '1,/^devices:/p' "$WORK/one-device.yaml" > "$WORK/calibration.yaml"
  for ((k = 0; k < n; k++)); do
    sed -n '/^  - device_id:/,$p' "$WORK/one-device.yaml" | sed "s/device_id: dev000/device_id: $(device_id "$k")/" \
      >> "$WORK/calibration.yaml"
  done
  {
    printf 'dds:\n  profiles_file: %s\n  domain_id: %d\nlog_level: info\nstatus_period_ms: 1000\n' "$PROFILES" "$DOMAIN"
    printf 'batch_topics: %s\n' "$BATCH_TOPICS"
    printf 'link:\n  udp:\n    listen: 127.0.0.1:5610\ndevices:\n'
    for ((k = 0; k < n; k++)); do
      printf '  - {index: %d, device_id: %s}\n' "$k" "$(device_id "$k")"
    done
    sed -n '/^downlink:/,$p' "$SOURCE_DIR/deploy/config/sensor_bridge.yaml"
  } > "$WORK/sensor_bridge.yaml"
}

printf '%-8s %-28s %-12s %-24s %-10s %-32s %s\n' devices "deadline misses (est/cls/bridge)" "input gaps" \
  "answer age median / p99" "dev0 valid" "CPU % of a core (bridge/est/cls)" "RSS MiB (bridge/est/cls)" |
  tee "$WORK/table.txt"
for n in $DEVICE_COUNTS; do
  configure "$n"
  start estimator "$BUILD_DIR/services/estimator/estimator" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
  start classifier "$BUILD_DIR/services/classifier/classifier" -c "$WORK/classifier.yaml"
  start bridge "$BUILD_DIR/services/sensor_bridge/sensor_bridge" -c "$WORK/sensor_bridge.yaml"
  wait_for_log estimator running 60
  wait_for_log classifier running 60
  wait_for_log bridge link 60
  start mcu "$BUILD_DIR/tools/gait-mcu-sim/gait-mcu-sim" --udp-bridge 127.0.0.1:5610 --recording "$WORK/walk.csv" \
    --devices "$n" --start-delay-s 1 --linger-s 0.5 --print-every-s 0 --downlink-log "$WORK/downlink-$n.csv"
  sleep 5  # 1 s start delay, 2 s standing, the window filling
  declare -A ticks_before
  for service in bridge estimator classifier; do
    pid_var=PID_$service
    ticks_before[$service]=$(cpu_ticks "${!pid_var}" 2> /dev/null || echo 0)
  done
  window_start_ns=$(python3 -c 'import time; print(time.monotonic_ns())')
  "$BUILD_DIR/bench/gait-latency" --profiles-file "$PROFILES" --domain "$DOMAIN" status --seconds "$SECONDS_TO_RUN" \
    > "$WORK/status-$n.log" 2>&1 || true
  window_end_ns=$(python3 -c 'import time; print(time.monotonic_ns())')
  cpu="" rss="" stopped=""
  for service in bridge estimator classifier; do
    pid_var=PID_$service
    if ! kill -0 "${!pid_var}" 2> /dev/null; then  # overloaded or crashed: its log says why
      stopped+=" $service"
      cpu+=-/ rss+=-/
      continue
    fi
    ticks=$(($(cpu_ticks "${!pid_var}") - ticks_before[$service]))
    cpu+=$(awk -v t="$ticks" -v hz="$(getconf CLK_TCK)" -v s="$SECONDS_TO_RUN" 'BEGIN { printf "%.0f", 100 * t / hz / s }')/
    rss+=$(rss_mib "${!pid_var}")/
  done
  kill -TERM "$PID_mcu" 2> /dev/null || true
  wait "$PID_mcu" 2> /dev/null || true
  for service in bridge estimator classifier; do
    pid_var=PID_$service
    kill -TERM "${!pid_var}" 2> /dev/null || true
    wait "${!pid_var}" 2> /dev/null || true
  done
  PIDS=()
  misses=$(awk '/^deadline misses:/ { split($3, name, "@"); v[name[1]] = $4 }
    END { printf "%s/%s/%s", v["estimator"] + 0, v["classifier"] + 0, v["sensor_bridge"] + 0 }' "$WORK/status-$n.log")
  # Device 0's valid answers in the window, by their age at the bridge.
  awk -F, -v from="$window_start_ns" -v to="$window_end_ns" 'NR > 1 && $2 == 0 && $1 >= from && $1 < to && $3 == 1 { print $12 }' \
    "$WORK/downlink-$n.csv" | sort -n > "$WORK/age-$n.txt"
  read -r age valid <<< "$(awk -v expected="$(((window_end_ns - window_start_ns) / 5000000))" '{ v[NR] = $1 }
    END {
      p99 = int(NR * 0.99); if (p99 < 1) p99 = 1
      printf "%.0f/%.0fus %.1f%%\n", NR ? v[int((NR + 1) / 2)] : -1, NR ? v[p99] : -1, 100 * NR / expected
    }' "$WORK/age-$n.txt")"
  gaps=$(awk '/^sequence gaps: sensor_bridge@/ { print $4 }' "$WORK/status-$n.log")
  printf '%-8s %-28s %-12s %-24s %-10s %-32s %s%s\n' "$n" "$misses" "${gaps:-?}" "$age" "$valid" "${cpu%/}" "${rss%/}" \
    "${stopped:+   stopped during the row:$stopped (see their logs in $WORK)}" | tee -a "$WORK/table.txt"
done
echo "setup: one host (loopback), $(nproc) cores, scheduling: ${REALTIME[*]:-default}, ${SECONDS_TO_RUN} s per row; logs in $WORK"

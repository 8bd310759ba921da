#!/usr/bin/env bash
# End-to-end latency and memory of the live pipeline, against a bare Fast DDS
# round trip measured in the same run (docs: README "End-to-end latency").
#
#   bench/latency/run.sh [--build-dir DIR] [--seconds S] [--two-hosts] [--realtime-priority P] [--mcu-offset-us US]
#                        [--secure [--protection KIND] | --live-view [--no-page] | --against-profiles FILE
#                         | --recorder-on-the-path | --without-recorder | --recorder-from-samples | --idle-polling] [--work DIR]
#
# 0. Floor: gait-udp-floor ping (bridge side) sends a 64-byte UDP datagram
#    every 5 ms to gait-udp-floor echo (companion side), which sends it back
#    at once — no DDS, no serialisation: what any transport must at least cost.
# 1. Reference: gait-latency ping (the bridge's part) publishes gait/imu at
#    200 Hz; two gait-latency echo processes (the estimator's and the
#    classifier's part) answer each sample at once on gait/phase and gait/mode
#    — same types, topics and QoS profiles, no computation. Per sample: send →
#    both answers back.
# 2. Pipeline: two simulated MCUs (two devices, 200 Hz each, over UDP) →
#    sensor_bridge → estimator + classifier (+ recorder) → back. Per valid
#    answer: the bridge's own age of it, from the IMU frame's arrival to the
#    second of the two estimates (gait-mcu-sim logs it as age_us). The two
#    MCUs send half a sample period apart, as two MCUs with clocks of their
#    own mostly do (--mcu-offset-us US: that far apart; 0: in step, so that
#    each sample of one device waits behind the other's at every stage).
#    Meanwhile: deadline misses counted by every service (gait/status) over
#    the walking window, and each service's resident memory at its end.
# 3. The compute per sample (features + both networks, bench_inference).
# --two-hosts puts the bridge side (ping, bridge, MCUs) and the companion side
# (echoes, estimator, classifier, recorder) in two network namespaces joined by
# a veth pair (needs root). --realtime-priority runs every process of both
# parts under SCHED_FIFO at priority P (chrt; needs root), except the
# recorder, which runs at P-1 as deploy/launch.sh runs it. --secure measures
# 1.-2. twice in the same run, open and then with DDS Security (identities
# made in --work with the governance of --protection KIND, default payload-origin;
# each process with the identity of the service it is or stands for), and
# prints both and their ratios. --live-view measures 2. twice in the same run,
# as it is and then watched: the live view running beside the services (on the
# companion side) with a Foxglove client subscribed to every channel and the
# page open in headless Chromium (tests/live_view/watch.mjs; --no-page: the
# client only, as when the browser runs on another computer), and prints the
# ratios and the live view's CPU and memory. --against-profiles FILE measures
# 0.-2. twice in the same run, with the shipped deploy/qos/gaitdds_profiles.xml
# and then with every process on FILE (another QoS choice), and prints the
# ratios. --recorder-on-the-path measures 0.-2. twice in the same run, with the
# recorder at P-1 and then at P, the priority of the control path (needs
# --realtime-priority); --without-recorder, with the recorder and then without
# it: what the recorder costs the pipeline; --recorder-from-samples, with the
# recorder reading the bundle topics (as shipped) and then the per-sample
# topics themselves, as the control path does; --idle-polling, as the machine
# idles by default and then with its CPUs kept awake (a process holds
# /dev/cpu_dma_latency at 0 µs, so an idle CPU polls instead of halting and a
# wake-up costs no exit to the hypervisor or deep sleep state; needs root).
# Prints one table per mode; the raw logs stay in --work.
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/../.." && pwd)
BUILD_DIR=$SOURCE_DIR/build/release
SECONDS_TO_RUN=60
MCU_OFFSET_US=2500
TWO_HOSTS=0
REALTIME=()
REALTIME_PRIORITY=
WORK=/tmp/gaitdds-latency
MODES=(open)
PROTECTION=payload-origin
WATCH_ARGS=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --build-dir) BUILD_DIR=$(cd "$2" && pwd); shift 2 ;;
    --seconds) SECONDS_TO_RUN=$2; shift 2 ;;
    --mcu-offset-us) MCU_OFFSET_US=$2; shift 2 ;;
    --two-hosts) TWO_HOSTS=1; shift ;;
    --realtime-priority) REALTIME=(chrt -f "$2"); REALTIME_PRIORITY=$2; shift 2 ;;
    --secure) MODES=(open secure); shift ;;
    --protection) PROTECTION=$2; shift 2 ;;
    --live-view) MODES=(open watched); shift ;;
    --no-page) WATCH_ARGS=(--no-page); shift ;;
    --against-profiles) MODES=(open profiles); AGAINST_PROFILES=$(realpath "$2"); shift 2 ;;
    --recorder-on-the-path) MODES=(open recorder-on-the-path); shift ;;
    --without-recorder) MODES=(open without-recorder); shift ;;
    --recorder-from-samples) MODES=(open recorder-from-samples); shift ;;
    --idle-polling) MODES=(open idle-polling); shift ;;
    --work) WORK=$2; shift 2 ;;
    *) echo "usage: $0 [--build-dir DIR] [--seconds S] [--two-hosts] [--realtime-priority P] [--mcu-offset-us US] [--secure [--protection KIND] | --live-view [--no-page] | --against-profiles FILE | --recorder-on-the-path | --without-recorder | --recorder-from-samples | --idle-polling] [--work DIR]" >&2; exit 2 ;;
  esac
done
[[ $SECONDS_TO_RUN =~ ^[0-9]+$ && $SECONDS_TO_RUN -ge 10 ]] || { echo "run.sh: --seconds must be an integer >= 10" >&2; exit 2; }
[[ $MCU_OFFSET_US =~ ^[0-9]+$ && $MCU_OFFSET_US -lt 5000 ]] || { echo "run.sh: --mcu-offset-us must be an integer 0-4999 (within the 5 ms period)" >&2; exit 2; }
[[ -z $REALTIME_PRIORITY || ($REALTIME_PRIORITY =~ ^[0-9]+$ && $REALTIME_PRIORITY -ge 2 && $REALTIME_PRIORITY -le 99) ]] ||
  { echo "run.sh: --realtime-priority must be 2-99 (the recorder runs one below)" >&2; exit 2; }
[[ ${MODES[1]:-} != recorder-on-the-path || -n $REALTIME_PRIORITY ]] || { echo "run.sh: --recorder-on-the-path needs --realtime-priority" >&2; exit 2; }
[[ ${MODES[1]:-} != idle-polling || -w /dev/cpu_dma_latency ]] || { echo "run.sh: --idle-polling: cannot write /dev/cpu_dma_latency (needs root)" >&2; exit 2; }
LATENCY=$BUILD_DIR/bench/gait-latency
UDP_FLOOR=$BUILD_DIR/bench/gait-udp-floor
for program in "$LATENCY" "$UDP_FLOOR" "$BUILD_DIR/bench/bench_inference" "$BUILD_DIR/services/estimator/estimator"; do
  [[ -x $program ]] || { echo "run.sh: $program not built (cmake --build $BUILD_DIR)" >&2; exit 2; }
done
rm -rf "$WORK"
mkdir -p -m 700 "$WORK"
DOMAIN=71
PROFILES=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml
"$SOURCE_DIR/deploy/copy-configs.sh" "$WORK" "$DOMAIN"
sed 's/^streams_from: bundles$/streams_from: samples/' "$WORK/recorder.yaml" > "$WORK/recorder-from-samples.yaml"
grep -q '^streams_from: samples$' "$WORK/recorder-from-samples.yaml" ||
  { echo "run.sh: $WORK/recorder.yaml: no 'streams_from: bundles' line to change" >&2; exit 2; }

source "$SOURCE_DIR/bench/lib/processes.sh"
cleanup() {
  stop_all
  [[ $TWO_HOSTS -eq 0 ]] || two_hosts_down
}
trap cleanup EXIT
# Commands run directly, or in their namespace: `ip netns exec` execs the
# program, so a background job's pid is the service's own (for its memory).
source "$SOURCE_DIR/deploy/lib/scheduling.sh"
read -ra RECORDER_REALTIME <<< "$(scheduling_of recorder "$REALTIME_PRIORITY")"
bridge_side=("${REALTIME[@]}")
companion_side=("${REALTIME[@]}")
recorder_side=("${RECORDER_REALTIME[@]}")
# The live view and its watchers: on the companion, never real-time (as the launcher runs it).
viewer_side=()
if [[ $TWO_HOSTS -eq 1 ]]; then
  source "$SOURCE_DIR/deploy/lib/two_hosts.sh"
  two_hosts_up "gaitdds-latency-$$"
  bridge_side=(ip netns exec "$NS_BRIDGE" "${REALTIME[@]}")
  companion_side=(ip netns exec "$NS_COMPANION" "${REALTIME[@]}")
  recorder_side=(ip netns exec "$NS_COMPANION" "${RECORDER_REALTIME[@]}")
  viewer_side=(ip netns exec "$NS_COMPANION")
fi
start() {  # NAME bridge|companion|recorder|viewer COMMAND...
  local name=$1 side=$2
  shift 2
  local -n prefix=${side}_side
  run_logged "$name" "${prefix[@]}" "$@"
}
stop() { kill -TERM "${!1}" 2> /dev/null || true; wait "${!1}" 2> /dev/null || true; }

walk_s=$((SECONDS_TO_RUN + 6))
"$BUILD_DIR/tools/gait-sim/gait-sim" --out "$WORK/walk.csv" --seed 11 --stride-s 1.08 \
  --sequence "NW:2,LW:$((walk_s / 3)),SA:$((walk_s / 6)),LW:$((walk_s / 6)),SD:$((walk_s / 6)),LW:$((walk_s / 6))" > /dev/null
for device in right_shank left_shank; do
  "$BUILD_DIR/tools/gait-calibrate/gait-calibrate" "$WORK/walk.csv" --model "$SOURCE_DIR/models/sim/estimator.model" \
    --device-id "$device" -o "$WORK/calibration.yaml" > /dev/null
done
bridge_address=127.0.0.1
companion_address=127.0.0.1
[[ $TWO_HOSTS -eq 0 ]] || companion_address=10.77.0.2  # deploy/lib/two_hosts.sh
# Two devices on one bridge over UDP; the bridge answers whichever MCU sent
# last, so each answer reaches one of the two (both logs together hold all).
cat > "$WORK/sensor_bridge.yaml" << YAML
dds:
  profiles_file: $PROFILES
  domain_id: $DOMAIN
log_level: info
status_period_ms: 1000
link:
  udp:
    listen: $bridge_address:5600
devices:
YAML
for device in 0 1; do
  name=$([[ $device -eq 0 ]] && echo right_shank || echo left_shank)
  printf '  - {index: %d, device_id: %s, mounting: {anterior: +x, proximal: +y, right: +z}, acc_range_g: 16, gyro_range_dps: 2000}\n' \
    "$device" "$name" >> "$WORK/sensor_bridge.yaml"
done
sed -n '/^downlink:/,$p' "$SOURCE_DIR/deploy/config/sensor_bridge.yaml" >> "$WORK/sensor_bridge.yaml"
if [[ ${MODES[1]:-} == secure ]]; then
  "$SOURCE_DIR/deploy/security/make-identities.sh" "$WORK/identities" --days 1 --protection "$PROTECTION" \
    > "$WORK/identities.log"
fi

# compute_us: per-sample median (the benchmark's median_us counter) of the median repetition.
compute_us=$("$BUILD_DIR/bench/bench_inference" --benchmark_filter='BM_FeaturesAndBothNetworksPerSample$' \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2> /dev/null |
  awk '$1 ~ /_median$/ { for (i = 1; i <= NF; i++) if (sub(/^median_us=/, "", $i)) print $i }')

# measure MODE: 1. and 2. of the header, open or secure; prints its table.
measure() {
  local mode=$1
  local security=() latency_security=() profiles=$PROFILES
  [[ $mode != profiles ]] || profiles=$AGAINST_PROFILES
  security=(--profiles-file "$profiles")
  if [[ $mode == secure ]]; then
    security+=(--security-dir "$WORK/identities" --participant-profile gaitdds_participant_secure)
    latency_security=(--security-dir "$WORK/identities")
  fi
  if [[ $mode == idle-polling ]]; then
    # The request holds while the file stays open: a process of its own keeps it.
    run_logged idle_polling bash -c 'exec 3> /dev/cpu_dma_latency && printf 0x00000000 >&3 && echo holding && exec sleep infinity'
    wait_for_log idle_polling holding
  fi
  echo "== $mode: floor, plain UDP round trip, ${SECONDS_TO_RUN} s at 200 Hz"
  start udp_echo companion "$UDP_FLOOR" echo --listen "$companion_address:5700"
  wait_for_log udp_echo answering
  "${bridge_side[@]}" "$UDP_FLOOR" ping --to "$companion_address:5700" --seconds "$SECONDS_TO_RUN" \
    > "$WORK/udp-ping.log" 2>&1 || { cat "$WORK/udp-ping.log"; exit 1; }
  stop PID_udp_echo
  local floor
  floor=$(grep '^floor:' "$WORK/udp-ping.log")

  echo "== $mode: reference, bare Fast DDS round trip, ${SECONDS_TO_RUN} s at 200 Hz"
  start echo_phase companion "$LATENCY" --profiles-file "$profiles" --domain "$DOMAIN" "${latency_security[@]}" echo --reply phase
  start echo_mode companion "$LATENCY" --profiles-file "$profiles" --domain "$DOMAIN" "${latency_security[@]}" echo --reply mode
  wait_for_log echo_phase answering
  wait_for_log echo_mode answering
  "${bridge_side[@]}" "$LATENCY" --profiles-file "$profiles" --domain "$DOMAIN" "${latency_security[@]}" ping \
    --seconds "$SECONDS_TO_RUN" > "$WORK/ping.log" 2>&1 || { cat "$WORK/ping.log"; exit 1; }
  stop PID_echo_phase
  stop PID_echo_mode
  local reference
  reference=$(grep '^reference:' "$WORK/ping.log")

  echo "== $mode: pipeline, two devices, ${SECONDS_TO_RUN} s of walking at 200 Hz each"
  start estimator companion "$BUILD_DIR/services/estimator/estimator" -c "$WORK/estimator.yaml" \
    --calibration-file "$WORK/calibration.yaml" "${security[@]}"
  start classifier companion "$BUILD_DIR/services/classifier/classifier" -c "$WORK/classifier.yaml" "${security[@]}"
  local services=(bridge estimator classifier recorder) recorder_runs_as=recorder recorder_config=$WORK/recorder.yaml
  [[ $mode != recorder-from-samples ]] || recorder_config=$WORK/recorder-from-samples.yaml
  [[ $mode != recorder-on-the-path ]] || recorder_runs_as=companion
  if [[ $mode == without-recorder ]]; then
    services=(bridge estimator classifier)
  else
    start recorder "$recorder_runs_as" "$BUILD_DIR/services/recorder/recorder" -c "$recorder_config" "${security[@]}"
  fi
  start bridge bridge "$BUILD_DIR/services/sensor_bridge/sensor_bridge" -c "$WORK/sensor_bridge.yaml" "${security[@]}"
  if [[ $mode == watched ]]; then
    start live_view viewer "$BUILD_DIR/services/live_view/live_view" -c "$WORK/live_view.yaml" --port 18765
    wait_for_log live_view "serving the page"
  fi
  for service in "${services[@]:1}"; do wait_for_log "$service" "running"; done
  wait_for_log bridge "link"
  start_delay_s=3
  for device in 0 1; do
    start "mcu$device" bridge "$BUILD_DIR/tools/gait-mcu-sim/gait-mcu-sim" --udp-bridge "$bridge_address:5600" \
      --recording "$WORK/walk.csv" --device-index "$device" --start-delay-s "$start_delay_s" \
      --period-offset-us $((device * MCU_OFFSET_US)) --linger-s 0.5 \
      --print-every-s 0 --uplink-log "$WORK/uplink$device.csv" --downlink-log "$WORK/downlink$device.csv"
  done
  # The walking window: from 4 s into the walk (standing, window filling) for S s.
  sleep $((start_delay_s + 4))
  if [[ $mode == watched ]]; then
    # On the companion side, beside the live view (its loopback address).
    start watcher viewer node "$SOURCE_DIR/tests/live_view/watch.mjs" http://127.0.0.1:18765/ "$SECONDS_TO_RUN" \
      "${WATCH_ARGS[@]}"
    wait_for_log watcher "watching:"
  fi
  start status bridge "$LATENCY" --profiles-file "$profiles" --domain "$DOMAIN" "${latency_security[@]}" status \
    --seconds "$SECONDS_TO_RUN"
  wait "$PID_status" || true
  local rss="" cpu=""
  if [[ $mode == watched ]]; then
    wait "$PID_watcher" || { tail -n 5 "$WORK/watcher.log"; exit 1; }
    services+=(live_view)
  fi
  for service in "${services[@]}"; do
    pid_var=PID_$service
    # The service's own process (the launcher of `ip netns exec` execs it).
    rss+="$service $(awk '/^VmRSS:/ { printf "%.1f MiB (%d kB)", $2 / 1024, $2 }' "/proc/${!pid_var}/status" 2> /dev/null ||
      echo "unknown (exited)"); "
  done
  for service in "${services[@]}"; do
    pid_var=PID_$service
    # CPU time since the service started (utime + stime, clock ticks) over its run.
    cpu+="$service $(awk -v hz="$(getconf CLK_TCK)" '{ printf "%.1f s", ($14 + $15) / hz }' "/proc/${!pid_var}/stat" 2> /dev/null ||
      echo "unknown"); "
  done
  wait "$PID_mcu0" "$PID_mcu1" || true
  for service in "${services[@]}"; do stop "PID_$service"; done

  # Answers of both devices in the walking window: S s from 4 s into the walk.
  window_start_ns=$(awk -F, 'NR == 2 { printf "%.0f", $1 + 4e9 }' "$WORK/downlink0.csv")
  window_end_ns=$(awk -v from="$window_start_ns" -v s="$SECONDS_TO_RUN" 'BEGIN { printf "%.0f", from + s * 1e9 }')
  awk -F, -v from="$window_start_ns" -v to="$window_end_ns" 'FNR > 1 && $1 >= from && $1 < to && $3 == 1 { print $12 }' \
    "$WORK/downlink0.csv" "$WORK/downlink1.csv" | sort -n > "$WORK/pipeline-age-us.txt"
  invalid=$(awk -F, -v from="$window_start_ns" -v to="$window_end_ns" 'FNR > 1 && $1 >= from && $1 < to && $3 != 1 { n++ } END { print n + 0 }' \
    "$WORK/downlink0.csv" "$WORK/downlink1.csv")
  pipeline=$(awk -v invalid="$invalid" '{ v[NR] = $1 }
    function at(q) { i = int(NR * q); if (i < NR * q) i++; return v[i < 1 ? 1 : i] }
    END { printf "%d valid answers, median %d us, p99 %d us, p99.9 %d us, max %d us; invalid answers %d",
            NR, at(0.5), at(0.99), at(0.999), v[NR], invalid }' "$WORK/pipeline-age-us.txt")
  # Each device's own median, and how far apart in the period the two MCUs
  # sent: within one answer's time of each other, the later device's sample
  # waits behind the other's at every stage.
  per_device=$(awk -F, -v from="$window_start_ns" -v to="$window_end_ns" 'FNR > 1 && $1 >= from && $1 < to && $3 == 1 { print $2, $12 }' \
    "$WORK/downlink0.csv" "$WORK/downlink1.csv" | sort -k1,1n -k2,2n | awk '
      { age[$1, ++n[$1]] = $2 }
      END { for (d = 0; d in n; d++) printf "%sdevice %d median %d us", d ? ", " : "", d, age[d, int((n[d] + 1) / 2)] }')
  mcus_apart_us=$(paste -d, <(awk -F, 'FNR > 1 { print $10 }' "$WORK/uplink0.csv") <(awk -F, 'FNR > 1 { print $10 }' "$WORK/uplink1.csv") |
    awk -F, '$1 != "" && $2 != "" { d = ($2 - $1) % 5000000 / 1000; if (d < 0) d = -d; print (d > 2500 ? 5000 - d : d) }' | sort -n | awk '{ v[NR] = $1 } END { printf "%d", v[int((NR + 1) / 2)] }')
  # The simulated MCUs are processes on the same VM: when one of them is
  # descheduled, samples stop and every deadline downstream trips, correctly.
  mcu_stalls=$(awk -F, -v from="$window_start_ns" -v to="$window_end_ns" 'FNR == 1 { prev = 0 }
    FNR > 1 && $10 >= from && $10 < to { if (prev > 0 && $10 - prev > 10e6) { n++ } if (prev > 0 && $10 - prev > worst) worst = $10 - prev; prev = $10 }
    END { printf "%d sends more than 10 ms after the previous one (longest %.1f ms)", n, worst / 1e6 }' \
    "$WORK/uplink0.csv" "$WORK/uplink1.csv")
  misses=$(grep '^deadline misses:' "$WORK/status.log" | sed 's/^deadline misses: //' | paste -sd, - | sed 's/,/, /g')

  echo
  echo "== $mode"
  echo "setup: $([[ $TWO_HOSTS -eq 1 ]] && echo 'two network namespaces (veth)' || echo 'one host (loopback)'), $(nproc) cores, scheduling: ${REALTIME[*]:-default}"
  echo "plain UDP round trip $floor"
  echo "bare Fast DDS two-hop $reference"
  echo "pipeline: $pipeline"
  echo "pipeline per device: $per_device (the two MCUs' samples a median $mcus_apart_us us apart, of the 5000 us period)"
  echo "compute per sample (features + both networks): ${compute_us} us"
  echo "deadline misses in the ${SECONDS_TO_RUN} s window: $misses"
  echo "simulated MCUs in the window: $mcu_stalls"
  echo "resident memory after ${SECONDS_TO_RUN} s: $rss"
  echo "CPU time of each service over its run: $cpu"
  awk -v ref="$reference" -v pipe="$pipeline" -v c="$compute_us" 'BEGIN {
    match(ref, /median [0-9]+/); r = substr(ref, RSTART + 7, RLENGTH - 7)
    match(pipe, /median [0-9]+/); p = substr(pipe, RSTART + 7, RLENGTH - 7)
    printf "median ratio: pipeline / (bare two-hop + compute) = %d / (%d + %.1f) = %.2f (target <= 1.5)\n", p, r, c, p / (r + c)
  }'
  awk -v floor="$floor" -v ref="$reference" -v pipe="$pipeline" 'BEGIN {
    match(floor, /median [0-9]+/); f = substr(floor, RSTART + 7, RLENGTH - 7)
    match(floor, /p99 [0-9]+/); fp = substr(floor, RSTART + 4, RLENGTH - 4)
    match(ref, /median [0-9]+/); r = substr(ref, RSTART + 7, RLENGTH - 7)
    match(pipe, /median [0-9]+/); p = substr(pipe, RSTART + 7, RLENGTH - 7)
    match(pipe, /p99 [0-9]+/); pp = substr(pipe, RSTART + 4, RLENGTH - 4)
    printf "against the UDP floor: pipeline median %d / %d = %.2f (target <= 2.5), p99 %d / %d = %.2f; bare two-hop median %.2f\n",
      p, f, p / f, pp, fp, pp / fp, r / f
  }'
  [[ $mode != idle-polling ]] || stop PID_idle_polling
  printf '%s\n' "$floor" > "$WORK/$mode-floor.txt"
  printf '%s\n' "$reference" > "$WORK/$mode-reference.txt"
  printf '%s\n' "$pipeline" > "$WORK/$mode-pipeline.txt"
}

for mode in "${MODES[@]}"; do
  measure "$mode"
done
if [[ ${#MODES[@]} -gt 1 ]]; then
  echo
  other=${MODES[1]}
  awk -v other="$other" '
    function field(text, name) { if (match(text, name " [0-9]+")) return substr(text, RSTART + length(name) + 1, RLENGTH - length(name) - 1); return 0 }
    FNR == 1 { line[FILENAME] = $0 }
    END {
      for (f in line) { split(f, parts, "/"); key = parts[length(parts)]; text[key] = line[f] }
      printf "%s / open, bare two-hop: median %.2f, p99 %.2f\n", other,
        field(text[other "-reference.txt"], "median") / field(text["open-reference.txt"], "median"),
        field(text[other "-reference.txt"], "p99") / field(text["open-reference.txt"], "p99")
      printf "%s / open, pipeline:     median %.2f, p99 %.2f\n", other,
        field(text[other "-pipeline.txt"], "median") / field(text["open-pipeline.txt"], "median"),
        field(text[other "-pipeline.txt"], "p99") / field(text["open-pipeline.txt"], "p99")
    }' "$WORK"/{open,"$other"}-{reference,pipeline}.txt
fi

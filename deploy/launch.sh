#!/usr/bin/env bash
# Starts one gaitdds role on this computer and keeps it running
# (deploy/README.md#launch):
#
#   deploy/launch.sh bridge|companion|all [options]
#
#   bridge     sensor_bridge (next to the prosthesis MCU)
#   companion  estimator, classifier, recorder, live_view
#   all        all five on one computer
#
# Each service runs under a supervisor: a crash (a signal or a non-zero exit)
# restarts it after a back-off of 0.5 s, doubling to --max-backoff-s and
# reset after 30 s of running; exit code 2 (bad configuration, model or
# calibration file) is not retried — the launcher stops everything and exits 2.
# Ctrl-C or SIGTERM stops every service with SIGTERM (SIGKILL after 5 s) and
# exits 0. Fast DDS shared-memory files left by dead processes are removed at
# start (`fastdds shm clean`).
#
# Options:
#   --config-dir DIR          the services' YAML files (default: deploy/config)
#   --bin-dir DIR             where sensor_bridge, estimator, classifier, recorder, live_view are: an
#                             install's bin/ or a build folder (default: build/release, else $PATH)
#   --log-dir DIR             one log per service (default: ./gaitdds-logs)
#   --serial-device DEV       sensor_bridge: the MCU's serial port (overrides its YAML)
#   --calibration-file FILE   estimator: calibration to load and save (see docs/calibration.md)
#   --discovery-server ADDR:PORT
#                             discover through a Fast DDS discovery server instead of
#                             multicast (networks without multicast)
#   --profiles-file FILE      the profiles file whose discovery-client profile to use
#                             (default: deploy/qos/gaitdds_profiles.xml)
#   --run-discovery-server    also run that server here (fast-discovery-server, supervised)
#   --secure DIR              DDS Security with the identities in DIR (deploy/security/
#                             make-identities.sh; docs/security.md): every service
#                             authenticates, may publish only its own topics, and all
#                             gait data is encrypted. Without it the services run open
#                             (development only) and each says so at start
#   --no-live-view            leave the live view out (companion and all)
#   --max-backoff-s S         longest wait before a restart (default 8)
#   --realtime-priority P     run the control path (sensor_bridge, estimator, classifier)
#                             under SCHED_FIFO at priority P (2-99; needs root or
#                             CAP_SYS_NICE): on a loaded computer it is what keeps the
#                             10 ms deadlines (README, "End-to-end latency"). The recorder
#                             runs at P-1: it only watches the path, and must never hold a
#                             core an answer is waiting for. The live view runs at normal
#                             priority: it serves people
#   --keep-cpus-awake         hold the CPUs' wake-up latency at 0 µs while running
#                             (/dev/cpu_dma_latency; needs root): an idle CPU polls
#                             instead of sleeping, so an answer is not kept waiting for a
#                             CPU to wake. It costs power: each idle CPU runs flat out
#                             (docs/performance.md, "Sleeping CPUs")
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/.." && pwd)

# usage [EXIT_CODE]: the header above; on stdout for --help (exit 0), on stderr otherwise.
usage() {
  local code=${1:-2}
  if [[ $code -eq 0 ]]; then
    sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
  else
    sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' >&2
  fi
  exit "$code"
}
die() {
  echo "launch: $*" >&2
  exit 2
}

[[ $# -ge 1 ]] || usage
role=$1
shift
case $role in
  bridge) services=(sensor_bridge) ;;
  companion) services=(estimator classifier recorder live_view) ;;
  all) services=(estimator classifier recorder live_view sensor_bridge) ;;
  -h | --help) usage 0 ;;
  *) die "role must be bridge, companion or all, got '$role'" ;;
esac

config_dir=$SOURCE_DIR/deploy/config
bin_dir=
log_dir=$PWD/gaitdds-logs
serial_device=
calibration_file=
discovery_server=
profiles_file=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml
run_discovery_server=false
security_dir=
max_backoff_s=8
realtime_priority=
keep_cpus_awake=false
while [[ $# -gt 0 ]]; do
  case $1 in
    --config-dir) config_dir=${2:?--config-dir needs a folder}; shift 2 ;;
    --bin-dir) bin_dir=${2:?--bin-dir needs a folder}; shift 2 ;;
    --log-dir) log_dir=${2:?--log-dir needs a folder}; shift 2 ;;
    --serial-device) serial_device=${2:?--serial-device needs a device}; shift 2 ;;
    --calibration-file) calibration_file=${2:?--calibration-file needs a file}; shift 2 ;;
    --discovery-server) discovery_server=${2:?--discovery-server needs ADDR:PORT}; shift 2 ;;
    --profiles-file) profiles_file=${2:?--profiles-file needs a file}; shift 2 ;;
    --run-discovery-server) run_discovery_server=true; shift ;;
    --secure) security_dir=${2:?--secure needs the folder of make-identities.sh}; shift 2 ;;
    --no-live-view) services=("${services[@]/live_view}"); read -ra services <<< "${services[*]}"; shift ;;
    --max-backoff-s) max_backoff_s=${2:?--max-backoff-s needs seconds}; shift 2 ;;
    --realtime-priority) realtime_priority=${2:?--realtime-priority needs a priority}; shift 2 ;;
    --keep-cpus-awake) keep_cpus_awake=true; shift ;;
    -h | --help) usage 0 ;;
    *) die "unknown option '$1' (--help lists them)" ;;
  esac
done

binary_of() {  # SERVICE → path of its executable
  if [[ -n $bin_dir && -x $bin_dir/services/$1/$1 ]]; then
    echo "$bin_dir/services/$1/$1"  # a CMake build folder
  elif [[ -n $bin_dir ]]; then
    echo "$bin_dir/$1"
  elif [[ -x $SOURCE_DIR/build/release/services/$1/$1 ]]; then
    echo "$SOURCE_DIR/build/release/services/$1/$1"
  elif [[ -x $SOURCE_DIR/../../bin/$1 ]]; then
    echo "$(cd "$SOURCE_DIR/../../bin" && pwd)/$1"  # an installed copy: PREFIX/share/gaitdds/deploy/launch.sh
  else
    command -v "$1" || die "$1 not found: build the project or give --bin-dir"
  fi
}

for service in "${services[@]}"; do
  [[ -f $config_dir/$service.yaml ]] || die "$config_dir/$service.yaml: no configuration for $service"
  [[ -x $(binary_of "$service") ]] || die "$(binary_of "$service"): not an executable"
done
if [[ -n $realtime_priority ]]; then
  [[ $realtime_priority =~ ^[0-9]+$ && $realtime_priority -ge 2 && $realtime_priority -le 99 ]] ||
    die "--realtime-priority must be 2-99 (the recorder runs one below), got '$realtime_priority'"
  chrt -f "$realtime_priority" true 2> /dev/null ||
    die "--realtime-priority: SCHED_FIFO not permitted (needs root or CAP_SYS_NICE)"
fi
if $keep_cpus_awake; then
  [[ -w /dev/cpu_dma_latency ]] || die "--keep-cpus-awake: cannot write /dev/cpu_dma_latency (needs root)"
fi
source "$SOURCE_DIR/deploy/lib/scheduling.sh"
mkdir -p "$log_dir"
log_dir=$(cd "$log_dir" && pwd)
run_dir=$(mktemp -d "${TMPDIR:-/tmp}/gaitdds-launch.XXXXXX")
trap 'rm -rf "$run_dir"' EXIT

say() { echo "$(date '+%F %T') launch: $*" | tee -a "$log_dir/launch.log"; }

# Discovery through a server: every service takes the discovery-client
# participant profile from a copy of the profiles file with the server's
# address in it (the services' YAML files stay as they are).
dds_args=()
if [[ -n $discovery_server ]]; then
  [[ $discovery_server =~ ^([^:]+):([0-9]+)$ ]] || die "--discovery-server must be ADDR:PORT, got '$discovery_server'"
  server_address=${BASH_REMATCH[1]}
  server_port=${BASH_REMATCH[2]}
  [[ -f $profiles_file ]] || die "$profiles_file: no such profiles file"
  client='<participant profile_name="gaitdds_participant_discovery_client">'
  grep -q "$client" "$profiles_file" || die "$profiles_file: has no gaitdds_participant_discovery_client profile"
  sed -e "\|$client|,\|</participant>|{s|<address>[^<]*</address>|<address>$server_address</address>|;
          s|<port>[^<]*</port>|<port>$server_port</port>|}" "$profiles_file" > "$run_dir/profiles.xml"
  dds_args=(--profiles-file "$run_dir/profiles.xml" --participant-profile gaitdds_participant_discovery_client)
fi

if [[ -n $security_dir ]]; then
  [[ -z $discovery_server ]] || die "--secure with --discovery-server is not supported (docs/security.md)"
  for service in "${services[@]}"; do
    [[ -f $security_dir/$service/identity.pem ]] ||
      die "$security_dir/$service/identity.pem: no identity for $service (deploy/security/make-identities.sh)"
  done
  security_dir=$(cd "$security_dir" && pwd)
  dds_args+=(--security-dir "$security_dir" --participant-profile gaitdds_participant_secure)
  say "DDS Security on: identities from $security_dir"
else
  say "DDS Security OFF: any program on this network can read and forge gait data (use --secure DIR)"
fi

if command -v fastdds > /dev/null; then
  fastdds shm clean > "$log_dir/shm-clean.log" 2>&1 || say "fastdds shm clean failed (see $log_dir/shm-clean.log)"
fi

stopping=false
# supervise NAME COMMAND...: runs COMMAND, restarting it after a crash.
supervise() {
  local name=$1
  shift
  local backoff_s=0.5 started child rc
  trap 'stopping=true' INT TERM
  while true; do
    if $stopping; then  # the stop came during a back-off
      return 0
    fi
    started=$SECONDS
    "$@" >> "$log_dir/$name.log" 2>&1 &
    child=$!
    echo "$child" > "$run_dir/$name.pid"
    say "$name started (pid $child)"
    rc=0
    wait "$child" || rc=$?
    while kill -0 "$child" 2> /dev/null; do  # a trapped TERM interrupted the wait
      rc=0
      wait "$child" || rc=$?
    done
    if $stopping; then
      say "$name stopped (exit $rc)"
      return 0
    fi
    if [[ $rc -eq 2 ]]; then
      say "$name refused to start (exit 2, bad configuration): $(grep -v '^\s*$' "$log_dir/$name.log" | tail -n 1)"
      say "$name: not restarted (its log: $log_dir/$name.log)"
      return 2
    fi
    if ((SECONDS - started >= 30)); then
      backoff_s=0.5
    fi
    say "$name died (exit $rc); restart in ${backoff_s} s"
    sleep "$backoff_s"
    backoff_s=$(awk -v b="$backoff_s" -v m="$max_backoff_s" 'BEGIN { b *= 2; print (b > m ? m : b) }')
  done
}

supervisors=()
stop_all() {
  trap '' INT TERM
  say "stopping ${services[*]}"
  for pid in "${supervisors[@]}"; do
    kill -TERM "$pid" 2> /dev/null || true
  done
  for pid_file in "$run_dir"/*.pid; do
    [[ -e $pid_file ]] && kill -TERM "$(cat "$pid_file")" 2> /dev/null || true
  done
  local deadline=$((SECONDS + 5))
  for pid_file in "$run_dir"/*.pid; do
    [[ -e $pid_file ]] || continue
    local pid
    pid=$(cat "$pid_file")
    while kill -0 "$pid" 2> /dev/null && ((SECONDS < deadline)); do
      sleep 0.1
    done
    if kill -0 "$pid" 2> /dev/null; then
      say "pid $pid did not stop within 5 s: SIGKILL"
      kill -KILL "$pid" 2> /dev/null || true
    fi
  done
  wait 2> /dev/null || true
  rm -rf "$run_dir"
}

if $run_discovery_server; then
  [[ -n $discovery_server ]] || die "--run-discovery-server needs --discovery-server ADDR:PORT"
  command -v fast-discovery-server > /dev/null || die "fast-discovery-server not found (Debian: fastdds-tools)"
  supervise discovery_server fast-discovery-server -i 0 -l "$server_address" -p "$server_port" &
  supervisors+=($!)
fi
if $keep_cpus_awake; then
  # The request holds while the file stays open: a process of its own keeps it
  # (stopped with the services), so that no service inherits it.
  bash -c 'exec 3> /dev/cpu_dma_latency && printf 0x00000000 >&3 && exec sleep infinity' &
  echo "$!" > "$run_dir/cpu_latency_request.pid"
  say "CPUs kept awake: wake-up latency held at 0 us (/dev/cpu_dma_latency)"
fi
for service in "${services[@]}"; do
  args=(-c "$config_dir/$service.yaml" "${dds_args[@]}")
  [[ $service == sensor_bridge && -n $serial_device ]] && args+=(--serial-device "$serial_device")
  [[ $service == estimator && -n $calibration_file ]] && args+=(--calibration-file "$calibration_file")
  read -ra priority <<< "$(scheduling_of "$service" "$realtime_priority")"
  supervise "$service" "${priority[@]}" "$(binary_of "$service")" "${args[@]}" &
  supervisors+=($!)
done
trap 'stop_all; exit 0' INT TERM
say "role $role: ${services[*]} running (logs in $log_dir)"

# A supervisor only returns on its own when its service refused to start.
rc=0
wait -n "${supervisors[@]}" || rc=$?
stop_all
exit "$rc"

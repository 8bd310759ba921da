# The scheduling of each service under real-time priority P (deploy/README.md,
# "Real-time scheduling"). Sourced by deploy/launch.sh and bench/latency/run.sh,
# so that the benchmark measures what the launcher runs.
#   scheduling_of SERVICE [P]   the command prefix (chrt ...) that starts SERVICE;
#                               nothing without P, and nothing for the live view
scheduling_of() {
  local service=$1 priority=${2:-}
  [[ -n $priority ]] || return 0
  case $service in
    sensor_bridge | estimator | classifier) echo chrt -f "$priority" ;;
    recorder) echo chrt -f "$((priority - 1))" ;;  # it watches the path: never holds a core an answer waits for
    live_view) ;;
  esac
}

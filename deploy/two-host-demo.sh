#!/usr/bin/env bash
# The two-computer deployment on one machine (needs root for the network
# namespaces): the bridge role in one namespace with gait-mcu-sim playing the
# prosthesis MCU on a pseudo-terminal, the companion role in another, joined
# by a veth pair (10.77.0.1 ↔ 10.77.0.2) — DDS finds its way across by
# multicast, or with --discovery-server through a Fast DDS discovery server
# on the companion. Prints the live estimates coming back to the "MCU", then
# tears everything down (also on Ctrl-C).
#
#   deploy/two-host-demo.sh [BUILD_DIR] [--discovery-server]
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/.." && pwd)
BUILD_DIR=$SOURCE_DIR/build/release
discovery=()
for arg in "$@"; do
  case $arg in
    --discovery-server) discovery=(--discovery-server 10.77.0.2:11811) ;;
    *) BUILD_DIR=$(cd "$arg" && pwd) ;;
  esac
done
[[ $(id -u) -eq 0 ]] || { echo "two-host-demo: network namespaces need root" >&2; exit 2; }
source "$SOURCE_DIR/deploy/lib/two_hosts.sh"
RUN=$(mktemp -d /tmp/gaitdds-two-hosts.XXXXXX)
"$SOURCE_DIR/deploy/copy-configs.sh" "$RUN" 23
sed -i "s|online_walking_s: 20|online_walking_s: 10|" "$RUN/estimator.yaml"

pids=()
teardown() {
  kill -TERM "${pids[@]}" 2> /dev/null || true
  wait 2> /dev/null || true
  two_hosts_down
}
trap teardown EXIT
two_hosts_up "gaitdds-demo-$$"
companion_args=("${discovery[@]}")
[[ ${#discovery[@]} -eq 0 ]] || companion_args+=(--run-discovery-server)
on_companion "$SOURCE_DIR/deploy/launch.sh" companion --config-dir "$RUN" --bin-dir "$BUILD_DIR" \
  --log-dir "$RUN/companion" --calibration-file "$RUN/calibration.yaml" "${companion_args[@]}" > /dev/null &
pids+=($!)
on_bridge "$SOURCE_DIR/deploy/launch.sh" bridge --config-dir "$RUN" --bin-dir "$BUILD_DIR" --log-dir "$RUN/bridge" \
  --serial-device "$RUN/mcu" "${discovery[@]}" > /dev/null &
pids+=($!)

echo "gaitdds two-host demo: bridge at 10.77.0.1 (namespace $NS_BRIDGE), companion at 10.77.0.2"
echo "($NS_COMPANION), ${discovery[*]:-multicast discovery}; logs in $RUN. gait-mcu-sim plays the MCU at 200 Hz."
echo
on_bridge "$BUILD_DIR/tools/gait-mcu-sim/gait-mcu-sim" --pty "$RUN/mcu" --scenario demo --start-delay-s 3 \
  --print-every-s 2 --downlink-log "$RUN/downlink.csv"
echo
grep -h "status:" "$RUN"/bridge/sensor_bridge.log | tail -n 1 | sed "s|^[0-9-]* [0-9:.]* ||"

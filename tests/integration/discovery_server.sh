#!/usr/bin/env bash
# Discovery through a Fast DDS discovery server, for networks without
# multicast: the bridge and the companion in two network namespaces joined by
# a veth pair, both with --discovery-server 10.77.0.2:11811. While no server
# runs there they must never meet (so they really discover through it, not
# by multicast) and the bridge must send nothing but "invalid"; with the
# server (run by the companion's launcher) every sample must be answered, all
# valid after the window fills and equal to the offline pipeline. (This
# machine cannot block multicast itself: no netfilter or tc classifiers.)
# Needs root (ip netns): skips (77) without it.
source "$(dirname "$0")/lib.sh" "$1" "$2" 53
command -v fast-discovery-server > /dev/null || fail "fast-discovery-server not installed (Debian: fastdds-tools)"
use_two_hosts ds

run_walk() {  # NAME [launcher options...]: both roles and gait-mcu-sim over the walk
  local name=$1
  shift
  start "companion_$name" ip netns exec "$NS_COMPANION" "$LAUNCH" companion --config-dir "$WORK" \
    --bin-dir "$BUILD_DIR" --log-dir "$WORK/$name/companion" --calibration-file "$WORK/calibration.yaml" "$@"
  local bridge_args=("${@:1:2}")  # --discovery-server ADDR:PORT; the server runs on the companion only
  start "bridge_$name" ip netns exec "$NS_BRIDGE" "$LAUNCH" bridge --config-dir "$WORK" --bin-dir "$BUILD_DIR" \
    --log-dir "$WORK/$name/bridge" --serial-device "$WORK/mcu" "${bridge_args[@]}"
  start "mcu_sim_$name" ip netns exec "$NS_BRIDGE" "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" \
    --start-delay-s 4 --linger-s 0.5 --print-every-s 2 --uplink-log "$WORK/uplink.csv" \
    --downlink-log "$WORK/downlink.csv"
  local pid_var="PID_mcu_sim_$name"
  wait "${!pid_var}" || fail "gait-mcu-sim failed"
  cat "$WORK/mcu_sim_$name.log"
  stop "bridge_$name"
  stop "companion_$name"
}

make_walk NW:2,LW:8
run_walk no_server --discovery-server 10.77.0.2:11811
valid=$(awk -F, 'NR > 1 && $3 == 1 { n++ } END { print n + 0 }' "$WORK/downlink.csv")
[[ $valid -eq 0 ]] || fail "$valid valid answers although no discovery server runs"
echo "PASS: without the server the roles never meet; the bridge sent only invalid"

run_walk server --discovery-server 10.77.0.2:11811 --run-discovery-server
grep -q "discovery_server started" "$WORK/server/companion/launch.log" || fail "the discovery server was not started"
check_against_batch "$WORK/sensor_bridge.yaml" 540  # 2 s standing, the start of walking
echo "PASSED"

#!/usr/bin/env bash
# Confidentiality on the wire: the bridge and the companion computer in two
# network namespaces, the traffic between them captured with tcpdump. Open,
# the capture holds the device id of every sample and estimate
# ("right_shank") and the type names of endpoint discovery
# ("gaitdds::msg::ImuSample"); secured, it holds neither. (Participant
# discovery and the authentication handshake, with each role's permissions
# document, are not encrypted by DDS Security: docs/security.md.) Needs root (ip netns) and tcpdump: skips (77) without them.
source "$(dirname "$0")/lib.sh" "$1" "$2" 67
command -v tcpdump > /dev/null || skip_without_tool "the capture needs tcpdump (apt install tcpdump)"
use_two_hosts capture
chmod 700 "$WORK"
"$SOURCE_DIR/deploy/security/make-identities.sh" "$WORK/identities" --days 1 > "$WORK/identities.log" ||
  fail "make-identities.sh failed"
make_walk NW:1,LW:6

capture() {  # NAME [service args...]: one walk between the hosts, captured
  local name=$1
  shift
  start tcpdump ip netns exec "$NS_BRIDGE" tcpdump -i veth-bridge -U -s 0 -w "$WORK/$name.pcap" udp
  # Endpoint discovery is sent once, right after the participants meet: a
  # capture that opens late misses the type names.
  wait_for_log tcpdump "listening on veth-bridge"
  start estimator ip netns exec "$NS_COMPANION" "$ESTIMATOR" -c "$WORK/estimator.yaml" \
    --calibration-file "$WORK/calibration.yaml" "$@"
  start classifier ip netns exec "$NS_COMPANION" "$CLASSIFIER" -c "$WORK/classifier.yaml" "$@"
  start bridge ip netns exec "$NS_BRIDGE" "$BRIDGE" -c "$WORK/sensor_bridge.yaml" --serial-device "$WORK/mcu" "$@"
  wait_for_log estimator "running:"
  wait_for_log classifier "running:"
  wait_for_log bridge "link:"
  ip netns exec "$NS_BRIDGE" "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 \
    --linger-s 0.5 --print-every-s 0 --downlink-log "$WORK/$name-downlink.csv" > "$WORK/$name-mcu.log" 2>&1 ||
    fail "gait-mcu-sim failed"
  sleep 1.2  # one more gait/status
  stop bridge
  stop estimator
  stop classifier
  kill -INT "$PID_tcpdump"
  wait "$PID_tcpdump" || true
}
count() {  # PCAP TEXT
  grep -a -o -- "$2" "$1" | wc -l
}
valid() {
  awk -F, 'NR > 1 && $3 == 1 { n++ } END { print n + 0 }' "$1"
}

capture open
capture secure --security-dir "$WORK/identities" --participant-profile gaitdds_participant_secure
for name in open secure; do
  echo "$name: $(stat -c %s "$WORK/$name.pcap") bytes captured; 'right_shank' $(count "$WORK/$name.pcap" right_shank) times," \
    "'gaitdds::msg::ImuSample' $(count "$WORK/$name.pcap" gaitdds::msg::ImuSample) times; $(valid "$WORK/$name-downlink.csv") valid answers"
done
[[ $(count "$WORK/open.pcap" right_shank) -gt 1000 ]] || fail "the open capture should hold the device id of each sample"
[[ $(count "$WORK/open.pcap" gaitdds::msg::ImuSample) -gt 0 ]] || fail "the open capture should hold the type names"
[[ $(count "$WORK/secure.pcap" right_shank) -eq 0 ]] || fail "the secured capture holds the device id in plaintext"
[[ $(count "$WORK/secure.pcap" gaitdds::msg::ImuSample) -eq 0 ]] || fail "the secured capture holds the type names in plaintext"
[[ $(valid "$WORK/secure-downlink.csv") -gt 500 ]] || fail "secured across the hosts, too few valid answers"
echo "PASSED"

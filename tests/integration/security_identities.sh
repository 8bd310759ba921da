#!/usr/bin/env bash
# DDS Security identities and least privilege (docs/security.md):
#  * deploy/security/make-identities.sh keeps existing keys, writes them
#    0600 and refuses a folder others can read;
#  * a service refuses to start, with exit 2 and one line naming the file,
#    on a certificate from another CA, an expired certificate, permissions
#    signed by another CA or edited after signing, and governance signed by
#    another CA; and on a secure profile without identities or the reverse;
#  * a program with the read-only listener identity reads the estimates of
#    the secured pipeline, and cannot publish gait/phase.
source "$(dirname "$0")/lib.sh" "$1" "$2" 65
FORGER=$BUILD_DIR/tests/forger
PROFILES=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml
MAKE_IDENTITIES=$SOURCE_DIR/deploy/security/make-identities.sh
chmod 700 "$WORK"

ids=$WORK/identities
"$MAKE_IDENTITIES" "$ids" --days 1 > "$WORK/identities.log" || fail "make-identities.sh failed"
"$MAKE_IDENTITIES" "$WORK/other" --days 1 > /dev/null || fail "make-identities.sh failed"
"$MAKE_IDENTITIES" "$WORK/expired" --expired > /dev/null || fail "make-identities.sh --expired failed"

# The script itself.
[[ $(stat -c %a "$ids/estimator/identity.key") == 600 ]] || fail "a private key is not mode 0600"
before=$(sha256sum "$ids/estimator/identity.pem" "$ids/identity_ca.key")
"$MAKE_IDENTITIES" "$ids" > /dev/null || fail "re-running make-identities.sh failed"
[[ $(sha256sum "$ids/estimator/identity.pem" "$ids/identity_ca.key") == "$before" ]] ||
  fail "re-running make-identities.sh replaced existing keys"
mkdir -m 755 "$WORK/open"
if "$MAKE_IDENTITIES" "$WORK/open" > /dev/null 2> "$WORK/open.err"; then
  fail "make-identities.sh wrote keys into a world-readable folder"
fi
grep -q "readable by every user" "$WORK/open.err" || fail "no clear refusal: $(cat "$WORK/open.err")"
echo "make-identities.sh: keys 0600, kept on a re-run, world-readable folder refused"

# expect_refusal NAME DIR TEXT [args]: the estimator exits 2, its last line names TEXT.
expect_refusal() {
  local name=$1 dir=$2 text=$3
  shift 3
  local rc=0
  "$ESTIMATOR" -c "$WORK/estimator.yaml" --security-dir "$dir" "$@" > "$WORK/refusal-$name.log" 2>&1 || rc=$?
  local last
  last=$(tail -n 1 "$WORK/refusal-$name.log")
  [[ $rc -eq 2 ]] || fail "$name: the estimator exited $rc, not 2: $last"
  [[ $last == *"$text"* ]] || fail "$name: the last line does not name '$text': $last"
  echo "$name: refused: ${last#* error: }"
}
variant() {  # NAME: a copy of the good identities to spoil
  cp -a "$ids" "$WORK/$1"
  echo "$WORK/$1"
}
secure=(--participant-profile gaitdds_participant_secure)

dir=$(variant foreign_ca)
cp "$WORK/other/estimator/identity.pem" "$WORK/other/estimator/identity.key" "$dir/estimator/"
expect_refusal "certificate from another CA" "$dir" "$dir/estimator/identity.pem: not accepted by the identity CA" \
  "${secure[@]}"
expect_refusal "expired certificate" "$WORK/expired" "$WORK/expired/estimator/identity.pem: not accepted by the identity CA $WORK/expired/identity_ca.pem: certificate has expired" \
  "${secure[@]}"
dir=$(variant foreign_permissions)
cp "$WORK/other/estimator/permissions.p7s" "$dir/estimator/"
expect_refusal "permissions signed by another CA" "$dir" "$dir/estimator/permissions.p7s: signature not valid" \
  "${secure[@]}"
dir=$(variant edited_permissions)
sed -i 's|<topic>gait/status</topic>|<topic>gait/*</topic>|' "$dir/estimator/permissions.p7s"
! cmp -s "$dir/estimator/permissions.p7s" "$ids/estimator/permissions.p7s" || fail "the edit did not change the file"
expect_refusal "permissions edited after signing" "$dir" "$dir/estimator/permissions.p7s: signature not valid" \
  "${secure[@]}"
dir=$(variant foreign_governance)
cp "$WORK/other/governance.p7s" "$dir/"
expect_refusal "governance signed by another CA" "$dir" "$dir/governance.p7s: signature not valid" "${secure[@]}"
expect_refusal "identities with an insecure profile" "$ids" "loads no DDS Security plugins"
rc=0
"$ESTIMATOR" -c "$WORK/estimator.yaml" "${secure[@]}" > "$WORK/refusal-no-dir.log" 2>&1 || rc=$?
[[ $rc -eq 2 ]] && grep -q "is a DDS Security profile: set dds.security_dir" "$WORK/refusal-no-dir.log" ||
  fail "a secure profile without identities was not refused: $(tail -n 1 "$WORK/refusal-no-dir.log")"
echo "secure profile without identities: refused"

# Least privilege: the listener and the live view read, and cannot publish an estimate. Under
# the sanitizer five secured participants at 200 Hz are more than a 2-core
# machine carries (the services run 2-3x slower), so the walk plays at half
# speed there: the same samples, half the load.
make_walk NW:2,LW:8
speed=1
[[ -z ${GAITDDS_SANITIZED:-} ]] || speed=0.5
start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml" \
  --security-dir "$ids" "${secure[@]}"
start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml" --security-dir "$ids" "${secure[@]}"
start bridge "$BRIDGE" -c "$WORK/sensor_bridge.yaml" --serial-device "$WORK/mcu" --security-dir "$ids" "${secure[@]}"
wait_for_log estimator "running:"
wait_for_log classifier "running:"
wait_for_log bridge "link:"
start listener "$FORGER" --domain "$DOMAIN_ID" --profiles-file "$PROFILES" --security-dir "$ids" --role listener \
  --publish none --duration-s "$(awk -v s="$speed" 'BEGIN { print 6 + 10 / s }')"
rc=0
"$FORGER" --domain "$DOMAIN_ID" --profiles-file "$PROFILES" --security-dir "$ids" --role listener --publish phase \
  --duration-s 1 > "$WORK/listener-publish.log" 2>&1 || rc=$?
[[ $rc -eq 2 ]] && grep -q "cannot create the gait/phase writer" "$WORK/listener-publish.log" ||
  fail "the listener identity could publish gait/phase (exit $rc): $(cat "$WORK/listener-publish.log")"
echo "listener identity publishing gait/phase: $(tail -n 1 "$WORK/listener-publish.log")"
# The live view reads everything and may publish only its own gait/status.
for topic in phase mode; do
  rc=0
  "$FORGER" --domain "$DOMAIN_ID" --profiles-file "$PROFILES" --security-dir "$ids" --role live_view \
    --publish "$topic" --duration-s 1 > "$WORK/live-view-publish.log" 2>&1 || rc=$?
  [[ $rc -eq 2 ]] && grep -q "cannot create the gait/$topic writer" "$WORK/live-view-publish.log" ||
    fail "the live_view identity could publish gait/$topic (exit $rc): $(cat "$WORK/live-view-publish.log")"
done
echo "live_view identity publishing gait/phase and gait/mode: refused"
"$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 --print-every-s 4 \
  --speed "$speed" --downlink-log "$WORK/downlink.csv" > "$WORK/mcu-sim.log" 2>&1 || fail "gait-mcu-sim failed"
wait "$PID_listener" || fail "the listener failed"
echo "listener identity: $(tail -n 1 "$WORK/listener.log")"
read -r imu phase < <(sed -n 's/^forger: received \([0-9]*\) gait\/imu, \([0-9]*\) gait\/phase.*/\1 \2/p' "$WORK/listener.log")
sent=$(($(wc -l < "$WORK/walk.csv") - 1))
# Permission is all or nothing: a refused reader gets no sample. Estimates
# live 50 ms (their lifespan), so on a loaded machine a secured reader under
# the sanitizer misses some of them; half is far from none.
[[ ${imu:-0} -gt $((sent * 8 / 10)) && ${phase:-0} -gt $((sent / 2)) ]] ||
  fail "the listener identity did not read the secured topics (of $sent samples sent)"
forged=$(awk -F, 'NR > 1 && $3 == 1 && $7 > 29.9 && $7 < 30.1 { n++ } END { print n + 0 }' "$WORK/downlink.csv")
[[ $forged -eq 0 ]] || fail "forged values reached the MCU"
stop bridge
stop estimator
stop classifier
echo "PASSED"

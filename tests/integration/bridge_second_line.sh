#!/usr/bin/env bash
# The bridge's own defence when DDS Security is off or misconfigured
# (docs/security.md, "The bridge as a second line of defence"), mid-walk:
#  1. a second writer on gait/phase for the device (tests/integration/forger)
#     makes the downlink invalid with "publisher lost or duplicated" within
#     two sample periods, and valid again once it is gone;
#  2. the same forger's gait/calibration (statistics that would wreck every
#     estimate) is refused by the estimator and the classifier: it does not
#     come from a participant of the calibration source (calibration.
#     follow_from: estimator);
#  3. with the estimator and classifier killed, a forged pair for a sample
#     one million ahead of the MCU's is dropped (the bridge never received
#     that sample): the restarted services' answers are valid, not
#     "superseded".
source "$(dirname "$0")/lib.sh" "$1" "$2" 63
FORGER=$BUILD_DIR/tests/forger
PROFILES=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml

make_walk NW:2,LW:18
start_services
start mcu "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk.csv" --start-delay-s 1.5 --linger-s 0.5 \
  --print-every-s 4 --downlink-log "$WORK/downlink.csv"
sleep 7.5  # 6 s into the walk: calibrated, valid
"$FORGER" --domain "$DOMAIN_ID" --profiles-file "$PROFILES" --publish phase --forge-calibration \
  --wait-for-readers 1 --duration-s 2 > "$WORK/forger-second.log" 2>&1 ||
  fail "the forger failed"
sleep 1
kill -9 "$PID_estimator" "$PID_classifier"
for service in estimator classifier; do
  grep -q "refused a gait/calibration from 'forger'" "$WORK/$service.log" ||
    fail "the $service did not refuse the forged gait/calibration"
done
echo "forged gait/calibration: $(grep -m 1 "refused a gait/calibration" "$WORK/classifier.log" | sed 's/.*warning: //')"
sleep 0.5
"$FORGER" --domain "$DOMAIN_ID" --profiles-file "$PROFILES" --once --seq-offset 1000000 --duration-s 1 \
  > "$WORK/forger-ahead.log" 2>&1 || fail "the forger failed"
start estimator "$ESTIMATOR" -c "$WORK/estimator.yaml" --calibration-file "$WORK/calibration.yaml"
start classifier "$CLASSIFIER" -c "$WORK/classifier.yaml"
wait "$PID_mcu" || fail "gait-mcu-sim failed"
cat "$WORK/mcu.log" | tail -n 14
stop bridge

first_forged_ns=$(sed -n 's/^forger: first forged estimate at \([0-9]*\) ns.*/\1/p' "$WORK/forger-second.log")
[[ -n $first_forged_ns && $first_forged_ns -gt 0 ]] || fail "the second writer wrote nothing: $(cat "$WORK/forger-second.log")"
read -r alarm_after_ms valid_again_after_ms < <(awk -F, -v t0="$first_forged_ns" '
  NR > 1 && $1 >= t0 && alarm < 0 && int($4 / 8) % 2 == 1 { alarm = ($1 - t0) / 1e6; alarm_t = $1 }
  NR > 1 && alarm >= 0 && again < 0 && $3 == 1 && $1 > alarm_t { again = ($1 - t0) / 1e6 }
  BEGIN { alarm = -1; again = -1 }
  END { printf "%.1f %.1f\n", alarm, again }' "$WORK/downlink.csv")
echo "second writer on gait/phase: downlink invalid ${alarm_after_ms} ms after its first estimate," \
  "valid again ${valid_again_after_ms} ms after it (it ran 2 s)"
grep -q "ALARM: a second publisher on gait/phase" "$WORK/bridge.log" || fail "no alarm in the bridge's log"
awk -v a="$alarm_after_ms" 'BEGIN { exit !(a >= 0 && a <= 10) }' ||
  fail "the second writer's alarm came ${alarm_after_ms} ms after its first estimate (at most 10 ms)"
awk -v a="$valid_again_after_ms" 'BEGIN { exit !(a > 0) }' || fail "never valid again after the second writer left"

forged=$(awk -F, 'NR > 1 && $3 == 1 && $7 > 29.9 && $7 < 30.1 { n++ } END { print n + 0 }' "$WORK/downlink.csv")
ahead=$(awk -F, 'NR > 1 && $5 >= 1000000 { n++ } END { print n + 0 }' "$WORK/downlink.csv")
forged_pair_ns=$(sed -n 's/^forger: first forged estimate at \([0-9]*\) ns.*/\1/p' "$WORK/forger-ahead.log")
[[ -n $forged_pair_ns && $forged_pair_ns -gt 0 ]] || fail "no forged pair was sent: $(cat "$WORK/forger-ahead.log")"
read -r valid_after superseded_after < <(awk -F, -v t0="$forged_pair_ns" '
  NR > 1 && $1 > t0 { if ($3 == 1) v++; if (int($4 / 64) % 2 == 1) s++ }
  END { print v + 0, s + 0 }' "$WORK/downlink.csv")
echo "after the forged pair one million ahead and the restart: $valid_after valid, $superseded_after superseded;" \
  "$ahead frames for the forged sample, $forged forged values sent valid"
[[ $forged -eq 0 ]] || fail "forged values reached the MCU as valid"
[[ $ahead -eq 0 ]] || fail "a frame went down for a sample the MCU never sent"
[[ $valid_after -gt 1000 ]] || fail "the restarted services' answers were not valid ($valid_after)"
[[ $superseded_after -lt 20 ]] || fail "the forged sample superseded the real answers ($superseded_after)"
echo "PASSED"

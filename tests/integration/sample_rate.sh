#!/usr/bin/env bash
# Models made for 200 Hz must not drive a prosthesis whose MCU samples at
# another rate: at 190 Hz and at 400 Hz every answer goes down invalid with
# the "sample rate" reason (0x1000); at 198 Hz (within 2 %) answers are valid.
# The rate is the MCU's own (mcu_time_us), measured by the bridge.
source "$(dirname "$0")/lib.sh" "$1" "$2" 59
make_walk NW:2,LW:8
start_services

# run_at RATE_HZ: stream the same walk sampled at RATE_HZ; prints "answers valid with_rate_bit".
run_at() {
  "$GAIT_SIM" --out "$WORK/walk-$1.csv" --sequence NW:2,LW:8 --seed 11 --stride-s 1.08 --angle-scale 1.03 \
    --sample-rate-hz "$1" > /dev/null
  "$MCU_SIM" --pty "$WORK/mcu" --recording "$WORK/walk-$1.csv" --start-delay-s 1 --linger-s 0.3 --print-every-s 0 \
    --downlink-log "$WORK/downlink-$1.csv" > "$WORK/mcu-sim-$1.log" 2>&1 || fail "gait-mcu-sim at $1 Hz failed"
  # Answers only (not watchdog frames), after the second the rate needs to be known (1 s start delay, 0.5 s of samples).
  awk -F, 'NR == 2 { t0 = $1 } NR > 1 && $4 < 32768 && $1 - t0 > 2.0e9 {
             n++; v += $3; r += (int($4 / 4096) % 2) } END { print n + 0, v + 0, r + 0 }' "$WORK/downlink-$1.csv"
}

for rate in 190 400; do
  read -r answers valid with_bit <<< "$(run_at $rate)"
  echo "$rate Hz: $answers answers, $valid valid, $with_bit with the sample-rate reason"
  [[ $answers -gt 100 ]] || fail "$rate Hz: too few answers to judge ($answers)"
  [[ $valid -eq 0 ]] || fail "$rate Hz: $valid valid answers from models made for 200 Hz"
  [[ $with_bit -eq $answers ]] || fail "$rate Hz: $((answers - with_bit)) answers without the sample-rate reason"
done
grep -q "the MCU samples at 4[0-9][0-9].[0-9] Hz" "$WORK/bridge.log" || fail "the bridge did not report the wrong rate"

read -r answers valid with_bit <<< "$(run_at 198)"
echo "198 Hz: $answers answers, $valid valid, $with_bit with the sample-rate reason"
[[ $with_bit -eq 0 ]] || fail "198 Hz (within 2 %): $with_bit answers refused for the sample rate"
[[ $valid -gt $((answers / 2)) ]] || fail "198 Hz: only $valid of $answers answers valid"
stop bridge
stop estimator
stop classifier
echo "PASSED"

#!/usr/bin/env bash
# Devices that come and go (docs/reliability.md, "Devices that come and go"):
#
#   bench/churn/run.sh [--build-dir DIR] [--devices N] [--concurrent K] [--device-s S]
#                      [--idle-release-s S] [--max-instances M] [--work DIR] [--check]
#
# One estimator and one classifier serve N devices, K at a time; each device
# streams S seconds of a simulated walk at 200 Hz on gait/imu and vanishes
# (gait-churn publishes as bridges would, and unregisters a device it gives
# up). The estimator calibrates every device online and publishes the
# calibration; the classifier follows it. Prints how many devices got valid
# phase and mode answers, each service's resident memory before the first
# device, with the first K devices, every minute and after the last device
# was released, the devices each released and the answers it could not write.
# --idle-release-s 0 shows what happens without releasing; --max-instances
# runs with fewer DDS instances per writer and reader than the shipped 512
# (a short run that still goes past the limit); --check exits 1 unless every
# device was answered and released with no failed write and the memory at the
# end is within 10 % of that with the first K devices.
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/../.." && pwd)
BUILD_DIR=$SOURCE_DIR/build/release
DEVICES=1000
CONCURRENT=16
DEVICE_S=10
IDLE_RELEASE_S=5
MAX_INSTANCES=""
CHECK=0
WORK=${TMPDIR:-/tmp}/gaitdds-churn
usage() {
  echo "usage: $0 [--build-dir DIR] [--devices N] [--concurrent K] [--device-s S] [--idle-release-s S]" \
    "[--max-instances M] [--work DIR] [--check]" >&2
  exit 2
}
while [[ $# -gt 0 ]]; do
  case $1 in
    --build-dir) BUILD_DIR=$(cd "$2" && pwd); shift 2 ;;
    --devices) DEVICES=$2; shift 2 ;;
    --concurrent) CONCURRENT=$2; shift 2 ;;
    --device-s) DEVICE_S=$2; shift 2 ;;
    --idle-release-s) IDLE_RELEASE_S=$2; shift 2 ;;
    --max-instances) MAX_INSTANCES=$2; shift 2 ;;
    --work) WORK=$2; shift 2 ;;
    --check) CHECK=1; shift ;;
    *) usage ;;
  esac
done
for value in "$DEVICES" "$CONCURRENT" "$DEVICE_S" "$IDLE_RELEASE_S" ${MAX_INSTANCES:+"$MAX_INSTANCES"}; do
  [[ $value =~ ^[0-9]+$ ]] || { echo "run.sh: '$value' is not a whole number" >&2; usage; }
done
[[ $DEVICE_S -ge 8 ]] || { echo "run.sh: --device-s must be >= 8 (standing 2 s, calibrating 3 s, settling)" >&2; exit 2; }
rm -rf "$WORK"
mkdir -p "$WORK"
DOMAIN=81
"$SOURCE_DIR/deploy/copy-configs.sh" "$WORK" "$DOMAIN"
PROFILES=$SOURCE_DIR/deploy/qos/gaitdds_profiles.xml
if [[ -n $MAX_INSTANCES ]]; then
  sed "s#<max_instances>512</max_instances>#<max_instances>$MAX_INSTANCES</max_instances>#" "$PROFILES" \
    > "$WORK/profiles.xml"
  PROFILES=$WORK/profiles.xml
fi
for service in estimator classifier; do
  sed -i "s#^  profiles_file: .*#  profiles_file: $PROFILES#; s#^  online_walking_s: .*#  online_walking_s: 3#;
    s#^idle_release_s: .*#idle_release_s: $IDLE_RELEASE_S#" "$WORK/$service.yaml"
  grep -q "^idle_release_s: $IDLE_RELEASE_S\$" "$WORK/$service.yaml" ||
    { echo "run.sh: $WORK/$service.yaml has no idle_release_s line to set" >&2; exit 1; }
done

source "$SOURCE_DIR/bench/lib/processes.sh"
trap stop_all EXIT
rss_kib() { awk '/^VmRSS:/ { print $2 }' "/proc/$1/status"; }
memory_row() {  # LABEL
  printf '%-34s %10s %10s\n' "$1" "$(rss_kib "$PID_estimator")" "$(rss_kib "$PID_classifier")" | tee -a "$WORK/memory.txt"
}

"$BUILD_DIR/tools/gait-sim/gait-sim" --out "$WORK/walk.csv" --seed 11 --stride-s 1.08 \
  --sequence "NW:2,LW:$((DEVICE_S + 2))" > /dev/null
run_logged estimator "$BUILD_DIR/services/estimator/estimator" -c "$WORK/estimator.yaml"
run_logged classifier "$BUILD_DIR/services/classifier/classifier" -c "$WORK/classifier.yaml"
wait_for_log estimator running 60
wait_for_log classifier running 60
sleep 2
printf '%-34s %10s %10s\n' "resident memory (KiB)" estimator classifier | tee "$WORK/memory.txt"
memory_row "before the first device"
run_logged churn "$BUILD_DIR/bench/gait-churn" --profiles-file "$PROFILES" --domain "$DOMAIN" \
  --recording "$WORK/walk.csv" --devices "$DEVICES" --concurrent "$CONCURRENT" --device-s "$DEVICE_S"
wait_for_log churn "devices," 60
sleep "$DEVICE_S"
memory_row "with the first $CONCURRENT devices"
first_estimator=$(rss_kib "$PID_estimator") first_classifier=$(rss_kib "$PID_classifier")
elapsed=0
while kill -0 "$PID_churn" 2> /dev/null; do
  sleep 1
  elapsed=$((elapsed + 1))
  if ((elapsed % 60 == 0)); then
    memory_row "after $((DEVICE_S + elapsed)) s ($(grep -c answered "$WORK/churn.log" || true) blocks)"
  fi
done
churn_rc=0
wait "$PID_churn" || churn_rc=$?
sleep $((IDLE_RELEASE_S + 2))
memory_row "after the last device was released"
end_estimator=$(rss_kib "$PID_estimator") end_classifier=$(rss_kib "$PID_classifier")

cat "$WORK/churn.log"
released() { grep -c "released after" "$WORK/$1.log" || true; }
unwritten() { grep -o "could not be written ([^;]*; [0-9]* so far" "$WORK/$1.log" | tail -n 1 | grep -o "[0-9]* so far" || echo "0 so far"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a / b }'; }
echo "released: estimator $(released estimator), classifier $(released classifier) of $DEVICES devices"
echo "answers not written: estimator $(unwritten estimator), classifier $(unwritten classifier)"
echo "memory at the end / with the first $CONCURRENT devices: estimator $(ratio "$end_estimator" "$first_estimator")," \
  "classifier $(ratio "$end_classifier" "$first_classifier") (target <= 1.10)"
echo "setup: $DEVICES devices, $CONCURRENT at a time, $DEVICE_S s each, idle_release_s $IDLE_RELEASE_S," \
  "max_instances ${MAX_INSTANCES:-512}, $(nproc) cores; logs in $WORK"
if ((CHECK)); then
  summary=$(grep '^churn:' "$WORK/churn.log")
  [[ $churn_rc -eq 0 && $summary == "churn: $DEVICES devices, $DEVICES answered valid"* ]] ||
    { echo "check failed: not every device was answered: $summary" >&2; exit 1; }
  [[ $(released estimator) -eq $DEVICES && $(released classifier) -eq $DEVICES ]] ||
    { echo "check failed: not every device was released" >&2; exit 1; }
  [[ $(unwritten estimator) == "0 so far" && $(unwritten classifier) == "0 so far" ]] ||
    { echo "check failed: answers could not be written" >&2; exit 1; }
  for pair in "$end_estimator $first_estimator" "$end_classifier $first_classifier"; do
    read -r end first <<< "$pair"
    ((end * 10 <= first * 11)) || { echo "check failed: memory grew by more than 10 %" >&2; exit 1; }
  done
  echo "check passed"
fi

#!/usr/bin/env bash
# Copies deploy/config/*.yaml into OUT_DIR with absolute paths to the QoS
# profiles and the models and the given DDS domain, so that a demo, a test or
# your own deployment runs on its own domain with files of its own.
#
#   deploy/copy-configs.sh OUT_DIR DOMAIN_ID [--estimator-model FILE] [--classifier-model FILE]
#
#   --estimator-model FILE   the estimator's model (default models/sim/estimator.model)
#   --classifier-model FILE  the classifier's model (default models/sim/classifier.model)
# Then: deploy/launch.sh all --config-dir OUT_DIR (deploy/README.md).
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/.." && pwd)
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
  exit 0
fi
usage_error() {
  echo "copy-configs.sh: $* (usage: deploy/copy-configs.sh OUT_DIR DOMAIN_ID [--estimator-model FILE] [--classifier-model FILE])" >&2
  exit 2
}
[[ $# -ge 2 ]] || usage_error "needs OUT_DIR and DOMAIN_ID"
[[ $2 =~ ^[0-9]+$ && $2 -le 232 ]] || usage_error "DOMAIN_ID must be 0..232, got '$2'"
out=$1
domain=$2
shift 2
declare -A models=([estimator]=$SOURCE_DIR/models/sim/estimator.model [classifier]=$SOURCE_DIR/models/sim/classifier.model)
while [[ $# -gt 0 ]]; do
  case $1 in
    --estimator-model | --classifier-model)
      role=${1#--}
      role=${role%-model}
      [[ -n ${2:-} && -f $2 ]] || usage_error "$1: '${2:-}' is not a file"
      models[$role]=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
      shift 2
      ;;
    *) usage_error "unknown option '$1'" ;;
  esac
done
mkdir -p "$out"
for service in sensor_bridge estimator classifier recorder live_view; do
  sed -e "s|profiles_file: ../qos/|profiles_file: $SOURCE_DIR/deploy/qos/|" \
      -e "s|^model: ../../models/sim/estimator.model|model: ${models[estimator]}|" \
      -e "s|^model: ../../models/sim/classifier.model|model: ${models[classifier]}|" \
      -e "s|domain_id: 0|domain_id: $domain|" \
      -e "s|output_dir: ../../recordings|output_dir: $(cd "$out" && pwd)/recordings|" \
      -e "s|web_dir: ../../services/live_view/web|web_dir: $SOURCE_DIR/services/live_view/web|" \
      "$SOURCE_DIR/deploy/config/$service.yaml" > "$out/$service.yaml"
done
# A model with another window than the paper's 60 samples (the tuned HuGaDB
# classifier: 93) needs it in its service's features: section.
for role in estimator classifier; do
  window=$(grep -a -m1 '^  window_length_samples:' "${models[$role]}" | awk '{ print $2 }' || true)
  if [[ -n $window && $window != 60 ]]; then
    printf '\nfeatures:\n  window_length_samples: %s  # the model'"'"'s\n' "$window" >> "$out/$role.yaml"
  fi
done

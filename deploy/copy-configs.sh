#!/usr/bin/env bash
# Copies deploy/config/*.yaml into OUT_DIR with absolute paths to the QoS
# profiles and default models and the given DDS domain, so that a demo or a
# test runs on its own domain with files of its own.
#   deploy/copy-configs.sh OUT_DIR DOMAIN_ID
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/.." && pwd)
out=$1
domain=$2
mkdir -p "$out"
for service in sensor_bridge estimator classifier recorder; do
  sed -e "s|profiles_file: ../qos/|profiles_file: $SOURCE_DIR/deploy/qos/|" \
      -e "s|model: ../../models/sim/|model: $SOURCE_DIR/models/sim/|" \
      -e "s|domain_id: 0|domain_id: $domain|" \
      -e "s|output_dir: ../../recordings|output_dir: $(cd "$out" && pwd)/recordings|" \
      "$SOURCE_DIR/deploy/config/$service.yaml" > "$out/$service.yaml"
done

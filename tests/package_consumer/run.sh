#!/usr/bin/env bash
# Installs the gaitdds build tree into a fresh prefix, builds the consumer
# and the example subscriber (examples/gait_listener) against that prefix
# only, and runs the consumer. Usage: run.sh <gaitdds-build-dir> <work-dir>
set -euo pipefail
build_dir=$1
work_dir=$2
here=$(cd "$(dirname "$0")" && pwd)

rm -rf "$work_dir"
cmake --install "$build_dir" --prefix "$work_dir/prefix" > "$work_dir.install.log" 2>&1 ||
  { cat "$work_dir.install.log"; exit 1; }
# The exported targets must not impose this machine's CPU on their users.
if grep -rn -- '-march' "$work_dir/prefix/lib/cmake/gaitdds"; then
  echo "package_consumer: the installed CMake package exports a -march flag (above)"
  exit 1
fi
# An installed copy runs a service with what it installed under share/gaitdds:
# the launcher's configuration copy, the QoS profiles and the default models.
share=$work_dir/prefix/share/gaitdds
"$share/deploy/copy-configs.sh" "$work_dir/config" 73 > /dev/null
"$work_dir/prefix/bin/estimator" -c "$work_dir/config/estimator.yaml" > "$work_dir.estimator.log" 2>&1 &
estimator=$!
for _ in $(seq 100); do
  grep -q "running:" "$work_dir.estimator.log" && break
  sleep 0.1
done
kill -TERM "$estimator"
rc=0
wait "$estimator" || rc=$?
if [[ $rc -ne 0 ]] || ! grep -q "running:" "$work_dir.estimator.log"; then
  echo "package_consumer: the installed estimator did not run with the installed configuration (exit $rc):"
  cat "$work_dir.estimator.log"
  exit 1
fi
"$share/deploy/launch.sh" --help > /dev/null
echo "package_consumer: the installed estimator ran with share/gaitdds's configuration, profiles and model"
cmake -S "$here" -B "$work_dir/build" -DCMAKE_PREFIX_PATH="$work_dir/prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work_dir/build"
"$work_dir/build/package_consumer"
# The example subscriber of examples/ builds from the installed package alone too.
cmake -S "$here/../../examples/gait_listener" -B "$work_dir/listener-build" -DCMAKE_PREFIX_PATH="$work_dir/prefix" \
  -DCMAKE_BUILD_TYPE=Release
cmake --build "$work_dir/listener-build"
test -x "$work_dir/listener-build/gait_listener"

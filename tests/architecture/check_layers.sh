#!/usr/bin/env bash
# The layers of gaitdds, checked on the sources: idl → core (real-time) →
# mcu_link → services → tools, with the offline library beside core.
#   - core/ (the real-time library) includes nothing from gaitdds/offline/;
#   - mcu_link/ and the services on the real-time path (sensor_bridge,
#     estimator, classifier, their shared layer) include nothing from it either;
#   - no library or service includes a tool's header.
# Prints every offending line and exits 1, or prints a summary and exits 0.
# Usage: check_layers.sh [repository-root]
set -uo pipefail
root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$root" || exit 1

failed=0
forbid() {  # forbid PATTERN DESCRIPTION DIR...
  local pattern=$1 description=$2
  shift 2
  local hits
  hits=$(grep -rnE --include='*.hpp' --include='*.cpp' --include='*.h' "#include [<\"]$pattern" "$@" 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "check_layers: $description:"
    echo "$hits" | sed 's/^/  /'
    failed=1
  fi
}

realtime_dirs=(core mcu_link services/common services/sensor_bridge services/estimator services/classifier)
for d in "${realtime_dirs[@]}"; do
  [ -d "$d" ] || { echo "check_layers: $d is missing (run from the repository root)"; exit 1; }
done
forbid 'gaitdds/offline/' "the real-time path includes the offline library" "${realtime_dirs[@]}"
forbid 'gaitdds/(service|sensor_bridge|recorder|live_view|mcu_link)/' "the core library includes a DDS or link layer" core offline
forbid 'gaitdds/tools/' "a library or service includes a tool's header" core offline mcu_link services
# CMake: the real-time targets must not link the offline library.
links=$(grep -nE 'target_link_libraries\((gaitdds_core|gaitdds_mcu_link|gaitdds_service|gaitdds_sensor_bridge|estimator|classifier)\b[^)]*offline' \
  core/CMakeLists.txt mcu_link/CMakeLists.txt services/*/CMakeLists.txt)
if [ -n "$links" ]; then
  echo "check_layers: a real-time target links gaitdds::offline:"
  echo "$links" | sed 's/^/  /'
  failed=1
fi
if [ $failed -ne 0 ]; then
  exit 1
fi
echo "check_layers: core, mcu_link and the real-time services include and link nothing from the offline library"

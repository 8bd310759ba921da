#!/usr/bin/env bash
# The README's second command, and what CI runs: the whole test suite, twice.
#   1. Release build (warnings as errors): unit tests, the installed-package
#      consumer test and the clang-format check.
#   2. AddressSanitizer + UndefinedBehaviorSanitizer build: the same unit tests,
#      at -O1 with line tables only (-g1): what ASan recommends, and it keeps
#      the suite's compile time in bounds on 2 cores. Benchmarks, examples
#      and the Cyclone DDS programs, which no test of this build runs, are
#      not built.
# Tests that need ../shared/data skip with a message when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
jobs=$(nproc)

run_suite() {
  local name=$1
  shift
  echo "=== test suite: $name build ==="
  cmake -S . -B "build/$name" -G Ninja "$@"
  cmake --build "build/$name"
  reports+=("$name=$PWD/build/$name/ctest-report.xml")
  ctest --test-dir "build/$name" --output-on-failure -j "$jobs" --output-junit "$PWD/build/$name/ctest-report.xml"
}
# At the end, pass or fail: every skipped test with its reason, and the
# totals of both builds. Under CI=true a test that lacks a tool, package or
# privilege fails instead of skipping (tests/lib/skip.sh); only absent
# ../shared/data may skip.
reports=()
summarise() {
  local status=$?
  echo
  [ ${#reports[@]} -eq 0 ] || scripts/skipped-tests.py "${reports[@]}"
  exit $status
}
trap summarise EXIT

run_suite release -DCMAKE_BUILD_TYPE=Release
# new_delete_type_mismatch=0: Fast DDS 2.9.1 itself allocates a
# StatisticsReaderImpl (64 B) and deletes it as an RTPSReader (56 B) when a
# participant is deleted — inside libfastrtps, which is not instrumented and
# not ours to fix. Every other ASan check stays on.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:new_delete_type_mismatch=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_suite asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DGAITDDS_SANITIZE=ON -DGAITDDS_BUILD_BENCHMARKS=OFF -DGAITDDS_BUILD_EXAMPLES=OFF

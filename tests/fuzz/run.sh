#!/usr/bin/env bash
# Builds one of the libFuzzer targets with clang (+ ASan, UBSan) and runs it:
# over its committed corpus (tests/fuzz/corpus/TARGET/), then for SECONDS
# seconds of new inputs (default 30). A crash or a broken invariant fails
# with the input that caused it saved in WORK_DIR.
#   tests/fuzz/run.sh TARGET WORK_DIR [SECONDS] [--update-corpus]
# TARGET: frame_decoder (the MCU frame decoder) or estimate_path (IMU frames
# through the bridge, both services and the downlink gate; needs
# GAITDDS_BUILD_DIR, a built tree for the generated types, and
# GAITDDS_SEED_TOOL, its make_estimate_path_seeds).
# --update-corpus merges what the run found into the committed corpus (minimised).
# Skips (77) without clang++ or libFuzzer (Debian: clang, libclang-rt-14-dev).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/skip.sh"
src=$(cd "$(dirname "$0")/../.." && pwd)
target=$1
work=$2
seconds=${3:-30}
update=${4:-}
clang=$(command -v clang++ || command -v clang++-14 || true)
if [[ -z $clang ]]; then
  skip_without_tool "clang++ not installed (apt install clang libclang-rt-14-dev)"
fi
rm -rf "$work"
mkdir -p "$work/new" "$work/obj"
sanitize=(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
includes=(-I "$src/mcu_link/include" -I "$src/core/include")
libs=()
case $target in
  frame_decoder)
    sources=("$src/mcu_link/src/frame_codec.cpp" "$src/mcu_link/src/cobs.cpp" "$src/mcu_link/src/link_key.cpp"
      "$src/core/src/io/crc32.cpp")
    libs=(-lcrypto)
    max_len=512
    ;;
  estimate_path)
    build=${GAITDDS_BUILD_DIR:?GAITDDS_BUILD_DIR: the build tree with the generated types}
    sources=("$src"/core/src/*/*.cpp "$build/idl/include/gaitdds/msg/gaitdds.cxx")
    for f in mcu_link/src/{frame_codec,cobs,link_key,raw_units,invalid_reasons}.cpp \
      services/common/src/{calibration_policy,estimate_vetting,inference_engine,service_warnings}.cpp \
      services/sensor_bridge/src/{downlink_gate,uplink_checker}.cpp \
      services/estimator/src/phase_output.cpp services/classifier/src/mode_output.cpp; do
      sources+=("$src/$f")
    done
    for d in services/common services/sensor_bridge services/estimator services/classifier; do
      includes+=(-I "$src/$d/include")
    done
    includes+=(-I "$build/idl/include" -isystem /usr/include/eigen3 -DEIGEN_MAX_ALIGN_BYTES=64
      -DGAITDDS_MODELS_DIR="\"$src/models/sim\"" -march=native -Wno-psabi)
    libs=(-lyaml-cpp -lspdlog -lfmt -lfastcdr -lfastrtps -lcrypto)
    max_len=16000  # 1000 samples, 5 s
    ;;
  *)
    echo "run.sh: unknown target '$target' (frame_decoder or estimate_path)" >&2
    exit 2
    ;;
esac
# Two unity translation units, one per core: Eigen and the Fast DDS headers
# are parsed twice instead of once per source. A source that does not
# compile shows up in build.log when linking fails.
half=$(((${#sources[@]} + 1) / 2))
for part in 0 1; do
  for source in "${sources[@]:part*half:half}"; do
    echo "#include \"$source\""
  done > "$work/obj/unity-$part.cpp"
  "$clang" -std=c++20 -g -O1 -fsanitize=fuzzer-no-link "${sanitize[@]}" "${includes[@]}" -c "$work/obj/unity-$part.cpp" \
    -o "$work/obj/unity-$part.o" 2>> "$work/build.log" &
done
wait || true
if ! "$clang" -std=c++20 -g -O1 -fsanitize=fuzzer "${sanitize[@]}" "${includes[@]}" \
  "$src/tests/fuzz/${target}_fuzz.cpp" "$work"/obj/unity-*.o "${libs[@]}" -o "$work/fuzz" 2>> "$work/build.log"; then
  if grep -q "libclang_rt.fuzzer\|cannot find -l" "$work/build.log"; then
    skip_without_tool "libFuzzer runtime missing (apt install libclang-rt-14-dev)"
  fi
  grep -v "Wpsabi" "$work/build.log" | head -n 40
  exit 1
fi
case $target in
  frame_decoder)
    "$clang" -std=c++20 -O1 "${includes[@]}" "$src/tests/fuzz/make_seeds.cpp" "${sources[@]}" "${libs[@]}" \
      -o "$work/make_seeds"
    "$work/make_seeds" "$work/new"
    ;;
  estimate_path)
    "${GAITDDS_SEED_TOOL:?GAITDDS_SEED_TOOL: make_estimate_path_seeds of that build}" "$work/new"
    ;;
esac
corpus=$src/tests/fuzz/corpus/$target
mkdir -p "$corpus"
cd "$work"
# The committed corpus first: every input in it must still pass.
./fuzz -runs=0 "$corpus" > corpus.log 2>&1 || { tail -n 40 corpus.log; exit 1; }
echo "corpus: $(find "$corpus" -type f | wc -l) inputs pass"
./fuzz -max_total_time="$seconds" -max_len="$max_len" -print_final_stats=1 new "$corpus" > fuzz.log 2>&1 ||
  { tail -n 40 fuzz.log; echo "FAIL: the fuzzer found a crash or a broken invariant (input saved in $work)"; exit 1; }
grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" fuzz.log
grep -E "cov: [0-9]+" fuzz.log | tail -n 1
if [[ $update == --update-corpus ]]; then
  mkdir -p merged
  ./fuzz -merge=1 merged "$corpus" new > merge.log 2>&1
  rm -f "$corpus"/*
  cp merged/* "$corpus"/
  echo "corpus: $(ls "$corpus" | wc -l) inputs written to $corpus"
fi
echo "PASS: ${seconds} s of fuzzing, no crash, every invariant held"

#!/usr/bin/env bash
# Builds the MCU frame decoder's fuzz target with clang's libFuzzer (+ ASan,
# UBSan) and runs it: over the committed corpus (tests/fuzz/corpus/), then
# for SECONDS seconds of new inputs (default 30). A crash or a broken
# invariant fails with the input that caused it saved in WORK_DIR.
#   tests/fuzz/run.sh WORK_DIR [SECONDS] [--update-corpus]
# --update-corpus merges what the run found into tests/fuzz/corpus/ (minimised).
# Skips (77) without clang++ or libFuzzer (Debian: clang, libclang-rt-14-dev).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib/skip.sh"
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$1
seconds=${2:-30}
update=${3:-}
clang=$(command -v clang++ || command -v clang++-14 || true)
if [[ -z $clang ]]; then
  skip_without_tool "clang++ not installed (apt install clang libclang-rt-14-dev)"
fi
rm -rf "$work"
mkdir -p "$work/new"
sources=("$src/mcu_link/src/frame_codec.cpp" "$src/mcu_link/src/cobs.cpp" "$src/core/src/io/crc32.cpp")
includes=(-I "$src/mcu_link/include" -I "$src/core/include")
if ! "$clang" -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined "${includes[@]}" \
  "$src/tests/fuzz/frame_decoder_fuzz.cpp" "${sources[@]}" -o "$work/frame_decoder_fuzz" 2> "$work/build.log"; then
  if grep -q "libclang_rt.fuzzer\|cannot find -l" "$work/build.log"; then
    skip_without_tool "libFuzzer runtime missing (apt install libclang-rt-14-dev)"
  fi
  cat "$work/build.log"
  exit 1
fi
"$clang" -std=c++20 -O1 "${includes[@]}" "$src/tests/fuzz/make_seeds.cpp" "${sources[@]}" -o "$work/make_seeds"
corpus=$src/tests/fuzz/corpus
"$work/make_seeds" "$work/new"
cd "$work"
# The committed corpus first: every input in it must still pass.
./frame_decoder_fuzz -runs=0 "$corpus" > corpus.log 2>&1 || { cat corpus.log; exit 1; }
echo "corpus: $(ls "$corpus" | wc -l) inputs pass"
./frame_decoder_fuzz -max_total_time="$seconds" -max_len=512 -print_final_stats=1 new "$corpus" > fuzz.log 2>&1 ||
  { tail -n 40 fuzz.log; echo "FAIL: the fuzzer found a crash or a broken invariant (input saved in $work)"; exit 1; }
grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" fuzz.log
grep -E "cov: [0-9]+" fuzz.log | tail -n 1
if [[ $update == --update-corpus ]]; then
  mkdir -p merged
  ./frame_decoder_fuzz -merge=1 merged "$corpus" new > merge.log 2>&1
  rm -f "$corpus"/*
  cp merged/* "$corpus"/
  echo "corpus: $(ls "$corpus" | wc -l) inputs written to $corpus"
fi
echo "PASS: ${seconds} s of fuzzing, no crash, every invariant held"

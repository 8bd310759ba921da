// libFuzzer target: the MCU frame decoder (mcu_link/frame_codec) on any
// bytes the link could deliver (docs/mcu-protocol.md). Besides not crashing
// (and no ASan/UBSan finding), the decoder must
//  - give the same messages and counters however the bytes are split,
//  - decode every message it accepts from what encode_frame makes of it again,
//  - never count more discarded bytes than it was given.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "gaitdds/mcu_link/frame_codec.hpp"

namespace {

using gaitdds::mcu_link::DecoderCounters;
using gaitdds::mcu_link::encode_frame;
using gaitdds::mcu_link::FrameDecoder;
using gaitdds::mcu_link::Message;

struct Decoded {
  std::vector<std::vector<std::uint8_t>> frames;  // each message as encode_frame writes it
  DecoderCounters counters;
};

// Feeds `bytes` in pieces that end at the given split points.
Decoded decode(std::span<const std::uint8_t> bytes, std::span<const std::size_t> splits) {
  Decoded out;
  FrameDecoder decoder([&](const Message& m) { out.frames.push_back(encode_frame(m)); });
  std::size_t begin = 0;
  for (const std::size_t end : splits) {
    decoder.feed(bytes.subspan(begin, end - begin));
    begin = end;
  }
  decoder.feed(bytes.subspan(begin));
  out.counters = decoder.counters();
  return out;
}

bool same_counters(const DecoderCounters& a, const DecoderCounters& b) {
  return a.frames_decoded == b.frames_decoded && a.crc_errors == b.crc_errors && a.cobs_errors == b.cobs_errors &&
         a.truncated_frames == b.truncated_frames && a.unknown_types == b.unknown_types &&
         a.bad_versions == b.bad_versions && a.overlong_frames == b.overlong_frames &&
         a.bytes_discarded == b.bytes_discarded;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  const Decoded whole = decode(bytes, {});
  if (whole.counters.frames_decoded != whole.frames.size() || whole.counters.bytes_discarded > size) {
    std::abort();
  }
  // Split points from the data itself, so the fuzzer explores them too.
  std::vector<std::size_t> splits;
  for (std::size_t i = 0; i < size; i += 1 + data[i] % 23) {
    splits.push_back(i);
  }
  const Decoded pieces = decode(bytes, splits);
  if (pieces.frames != whole.frames || !same_counters(pieces.counters, whole.counters)) {
    std::abort();
  }
  for (const auto& frame : whole.frames) {
    const Decoded again = decode(frame, {});
    if (again.frames.size() != 1 || again.frames.front() != frame || again.counters.rejected_frames() != 0) {
      std::abort();
    }
  }
  return 0;
}

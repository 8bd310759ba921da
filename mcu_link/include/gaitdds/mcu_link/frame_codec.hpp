#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "gaitdds/mcu_link/messages.hpp"

namespace gaitdds::mcu_link {

// One frame on the wire: COBS(type, version, fields..., CRC-32 LE) then 0x00.
[[nodiscard]] std::vector<std::uint8_t> encode_frame(const Message& message);

// Longest encoded frame the decoder accepts before it calls the bytes garbage.
inline constexpr std::size_t kMaxEncodedFrameBytes = 96;

// What the decoder could not use, by reason. Every byte that arrives is
// either part of a decoded frame or counted here.
struct DecoderCounters {
  std::uint64_t frames_decoded = 0;
  std::uint64_t crc_errors = 0;        // the frame's CRC-32 did not match
  std::uint64_t cobs_errors = 0;       // not valid COBS (corrupted stuffing)
  std::uint64_t truncated_frames = 0;  // shorter than its message type needs
  std::uint64_t unknown_types = 0;     // a message type this version does not know
  std::uint64_t bad_versions = 0;      // protocol version other than kProtocolVersion
  std::uint64_t overlong_frames = 0;   // no delimiter within kMaxEncodedFrameBytes: garbage
  std::uint64_t bytes_discarded = 0;   // bytes in every rejected frame

  [[nodiscard]] std::uint64_t rejected_frames() const {
    return crc_errors + cobs_errors + truncated_frames + unknown_types + bad_versions + overlong_frames;
  }
};

// Splits a byte stream into messages. Feed it whatever the link delivers,
// in pieces of any size; it calls `on_message` for each good frame and
// resynchronises at the next 0x00 after anything bad.
class FrameDecoder {
 public:
  using MessageHandler = std::function<void(const Message&)>;

  explicit FrameDecoder(MessageHandler on_message) : on_message_(std::move(on_message)) {}

  void feed(std::span<const std::uint8_t> bytes);
  [[nodiscard]] const DecoderCounters& counters() const { return counters_; }
  // Why the last frame was rejected, for a rate-limited log line.
  [[nodiscard]] const char* last_error() const { return last_error_; }

 private:
  void finish_frame();
  void reject(std::uint64_t DecoderCounters::*counter, const char* reason);

  MessageHandler on_message_;
  std::vector<std::uint8_t> pending_;
  bool discarding_ = false;
  DecoderCounters counters_;
  const char* last_error_ = "";
};

}  // namespace gaitdds::mcu_link

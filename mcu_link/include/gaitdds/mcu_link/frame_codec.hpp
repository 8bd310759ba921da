#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "gaitdds/mcu_link/link_key.hpp"
#include "gaitdds/mcu_link/messages.hpp"

namespace gaitdds::mcu_link {

// One frame on the wire, protocol version 1:
// COBS(type, version = 1, fields..., CRC-32 LE) then 0x00.
[[nodiscard]] std::vector<std::uint8_t> encode_frame(const Message& message);
// Version 2, authenticated: COBS(type, version = 2, fields..., counter u64 LE,
// MAC, CRC-32 LE) then 0x00; MAC = the first 8 bytes of HMAC-SHA-256 under
// `key` of everything from type to counter.
[[nodiscard]] std::vector<std::uint8_t> encode_authenticated_frame(const Message& message, const LinkKey& key,
                                                                   std::uint64_t counter);

// The frames of one sender: version 1 without a key; with one, version 2
// with a counter that grows by one per frame.
class FrameEncoder {
 public:
  FrameEncoder() = default;
  FrameEncoder(const LinkKey& key, std::uint64_t first_counter) : key_(key), next_counter_(first_counter) {}

  [[nodiscard]] std::vector<std::uint8_t> encode(const Message& message);
  [[nodiscard]] bool authenticated() const { return key_.has_value(); }

  // A first counter above any this sender used before, if its clock is
  // right: the UTC seconds now in the upper 32 bits (the documented choice).
  [[nodiscard]] static std::uint64_t counter_start_now();
  // Version 1 without a key; with one, version 2 counting from counter_start_now().
  [[nodiscard]] static FrameEncoder starting_now(const std::optional<LinkKey>& key) {
    return key ? FrameEncoder(*key, counter_start_now()) : FrameEncoder();
  }

 private:
  std::optional<LinkKey> key_;
  std::uint64_t next_counter_ = 0;
};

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
  // With a link key (version 2 only):
  std::uint64_t unauthenticated_frames = 0;  // a version 1 frame, which carries no MAC
  std::uint64_t mac_errors = 0;              // MAC mismatch: another key, or forged
  std::uint64_t replayed_frames = 0;         // counter not above the last accepted one
  std::uint64_t bytes_discarded = 0;         // bytes in every rejected frame

  [[nodiscard]] std::uint64_t rejected_frames() const {
    return crc_errors + cobs_errors + truncated_frames + unknown_types + bad_versions + overlong_frames +
           unauthenticated_frames + mac_errors + replayed_frames;
  }
};

// Splits a byte stream into messages. Feed it whatever the link delivers,
// in pieces of any size; it calls `on_message` for each good frame and
// resynchronises at the next 0x00 after anything bad. Without a key it takes
// version 1 frames; with one, only version 2 frames whose MAC is right and
// whose counter is above the last accepted one (the first is taken as it is).
class FrameDecoder {
 public:
  using MessageHandler = std::function<void(const Message&)>;

  explicit FrameDecoder(MessageHandler on_message, std::optional<LinkKey> key = std::nullopt)
      : on_message_(std::move(on_message)), key_(key) {}

  void feed(std::span<const std::uint8_t> bytes);
  [[nodiscard]] const DecoderCounters& counters() const { return counters_; }
  // Why the last frame was rejected, for a rate-limited log line.
  [[nodiscard]] const char* last_error() const { return last_error_; }

 private:
  void finish_frame();
  // The frame's message fields, once its version (and with a key, its MAC
  // and counter) are right; rejects it and returns nothing otherwise.
  std::optional<std::span<const std::uint8_t>> checked_fields(std::span<const std::uint8_t> body);
  void reject(std::uint64_t DecoderCounters::*counter, const char* reason);

  MessageHandler on_message_;
  std::optional<LinkKey> key_;
  std::optional<std::uint64_t> last_counter_;
  std::uint64_t pending_counter_ = 0;
  std::vector<std::uint8_t> pending_;
  bool discarding_ = false;
  DecoderCounters counters_;
  const char* last_error_ = "";
};

}  // namespace gaitdds::mcu_link

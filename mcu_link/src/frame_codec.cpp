#include "gaitdds/mcu_link/frame_codec.hpp"

#include <bit>
#include <chrono>
#include <cstring>
#include <type_traits>

#include "gaitdds/core/io/crc32.hpp"
#include "gaitdds/mcu_link/cobs.hpp"

namespace gaitdds::mcu_link {
namespace {

static_assert(std::endian::native == std::endian::little, "the wire format is little-endian; add byte swaps");

std::uint32_t crc_of(std::span<const std::uint8_t> bytes) { return core::io::crc32(std::as_bytes(bytes)); }

class PayloadWriter {
 public:
  PayloadWriter(MessageType type, std::uint8_t version) {
    put(static_cast<std::uint8_t>(type));
    put(version);
  }
  template <typename T>
  void put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    const auto offset = bytes_.size();
    bytes_.resize(offset + sizeof(T));
    std::memcpy(bytes_.data() + offset, &value, sizeof(T));
  }
  template <typename T, std::size_t N>
  void put(const std::array<T, N>& values) {
    for (const T& v : values) {
      put(v);
    }
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

class PayloadReader {
 public:
  explicit PayloadReader(std::span<const std::uint8_t> fields) : fields_(fields) {}
  template <typename T>
  void get(T& value) {
    static_assert(std::is_arithmetic_v<T>);
    if (offset_ + sizeof(T) > fields_.size()) {
      short_ = true;
      return;
    }
    std::memcpy(&value, fields_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
  }
  template <typename T, std::size_t N>
  void get(std::array<T, N>& values) {
    for (T& v : values) {
      get(v);
    }
  }
  // True when every field was present and nothing is left over.
  [[nodiscard]] bool exact() const { return !short_ && offset_ == fields_.size(); }

 private:
  std::span<const std::uint8_t> fields_;
  std::size_t offset_ = 0;
  bool short_ = false;
};

// One field list per message serves both directions, so encoder and decoder
// cannot disagree on the layout.
template <typename Io>
void fields(Io& io, ImuSampleMessage& m) {
  io.put_or_get(m.device_index, m.status, m.seq, m.mcu_time_us, m.acc_counts, m.gyro_counts);
}
template <typename Io>
void fields(Io& io, FootForceMessage& m) {
  io.put_or_get(m.device_index, m.status, m.seq, m.mcu_time_us, m.force_counts);
}
template <typename Io>
void fields(Io& io, ModeButtonMessage& m) {
  io.put_or_get(m.device_index, m.mode, m.press_seq, m.mcu_time_us, m.slope_known, m.slope_centideg);
}
template <typename Io>
void fields(Io& io, EstimateMessage& m) {
  io.put_or_get(m.device_index, m.valid, m.invalid_reasons, m.source_seq, m.phase_percent, m.slope_deg, m.mode,
                m.mode_probabilities, m.age_us);
}

struct Encoder {
  PayloadWriter& writer;
  template <typename... T>
  void put_or_get(const T&... values) {
    (writer.put(values), ...);
  }
};
struct Decoder {
  PayloadReader& reader;
  template <typename... T>
  void put_or_get(T&... values) {
    (reader.get(values), ...);
  }
};

constexpr MessageType type_of(const ImuSampleMessage&) { return MessageType::ImuSample; }
constexpr MessageType type_of(const FootForceMessage&) { return MessageType::FootForce; }
constexpr MessageType type_of(const ModeButtonMessage&) { return MessageType::ModeButton; }
constexpr MessageType type_of(const EstimateMessage&) { return MessageType::Estimate; }

template <typename M>
bool decode_as(std::span<const std::uint8_t> fields_bytes, Message& out) {
  M message;
  PayloadReader reader(fields_bytes);
  Decoder decoder{reader};
  fields(decoder, message);
  if (!reader.exact()) {
    return false;
  }
  out = message;
  return true;
}

constexpr std::size_t kHeaderBytes = 2;
constexpr std::size_t kCounterBytes = 8;
constexpr std::size_t kCrcBytes = 4;

std::vector<std::uint8_t> message_bytes(const Message& message, std::uint8_t version) {
  return std::visit(
      [version](auto m) {
        PayloadWriter writer(type_of(m), version);
        Encoder encoder{writer};
        fields(encoder, m);
        return std::move(writer.bytes());
      },
      message);
}

template <typename T>
void append_le(std::vector<std::uint8_t>& bytes, T value) {
  const auto offset = bytes.size();
  bytes.resize(offset + sizeof value);
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

std::vector<std::uint8_t> framed(std::vector<std::uint8_t> payload) {
  append_le(payload, crc_of(payload));
  std::vector<std::uint8_t> frame = cobs_encode(payload);
  frame.push_back(0);
  return frame;
}

}  // namespace

std::vector<std::uint8_t> encode_frame(const Message& message) {
  return framed(message_bytes(message, kProtocolVersion));
}

std::vector<std::uint8_t> encode_authenticated_frame(const Message& message, const LinkKey& key,
                                                     std::uint64_t counter) {
  std::vector<std::uint8_t> payload = message_bytes(message, kAuthenticatedProtocolVersion);
  append_le(payload, counter);
  const FrameMac mac = frame_mac(key, payload);
  payload.insert(payload.end(), mac.begin(), mac.end());
  return framed(std::move(payload));
}

std::vector<std::uint8_t> FrameEncoder::encode(const Message& message) {
  if (!key_) {
    return encode_frame(message);
  }
  return encode_authenticated_frame(message, *key_, next_counter_++);
}

std::uint64_t FrameEncoder::counter_start_now() {
  const auto seconds =
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  return static_cast<std::uint64_t>(seconds) << 32U;
}

void FrameDecoder::feed(std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t byte : bytes) {
    if (byte == 0) {
      if (discarding_) {
        discarding_ = false;
      } else if (!pending_.empty()) {
        finish_frame();
      }
      pending_.clear();
      continue;
    }
    if (discarding_) {
      ++counters_.bytes_discarded;
      continue;
    }
    pending_.push_back(byte);
    if (pending_.size() > kMaxEncodedFrameBytes) {
      reject(&DecoderCounters::overlong_frames, "no frame delimiter within the longest frame: garbage on the link");
      discarding_ = true;
      pending_.clear();
    }
  }
}

void FrameDecoder::reject(std::uint64_t DecoderCounters::*counter, const char* reason) {
  ++(counters_.*counter);
  counters_.bytes_discarded += pending_.size();
  last_error_ = reason;
}

void FrameDecoder::finish_frame() {
  const std::optional<std::vector<std::uint8_t>> payload = cobs_decode(pending_);
  if (!payload) {
    reject(&DecoderCounters::cobs_errors, "invalid COBS encoding");
    return;
  }
  if (payload->size() < kHeaderBytes + kCrcBytes) {
    reject(&DecoderCounters::truncated_frames, "frame shorter than header and CRC");
    return;
  }
  const std::span<const std::uint8_t> body(payload->data(), payload->size() - kCrcBytes);
  std::uint32_t received_crc = 0;
  std::memcpy(&received_crc, payload->data() + body.size(), kCrcBytes);
  if (crc_of(body) != received_crc) {
    reject(&DecoderCounters::crc_errors, "CRC-32 mismatch");
    return;
  }
  const std::optional<std::span<const std::uint8_t>> checked = checked_fields(body);
  if (!checked) {
    return;
  }
  const std::span<const std::uint8_t> field_bytes = *checked;
  Message message;
  bool known = true;
  bool complete = false;
  switch (static_cast<MessageType>(body[0])) {
    case MessageType::ImuSample:
      complete = decode_as<ImuSampleMessage>(field_bytes, message);
      break;
    case MessageType::FootForce:
      complete = decode_as<FootForceMessage>(field_bytes, message);
      break;
    case MessageType::ModeButton:
      complete = decode_as<ModeButtonMessage>(field_bytes, message);
      break;
    case MessageType::Estimate:
      complete = decode_as<EstimateMessage>(field_bytes, message);
      break;
    default:
      known = false;
  }
  if (!known) {
    reject(&DecoderCounters::unknown_types, "unknown message type");
    return;
  }
  if (!complete) {
    reject(&DecoderCounters::truncated_frames, "frame length does not match its message type");
    return;
  }
  if (key_) {
    last_counter_ = pending_counter_;
  }
  ++counters_.frames_decoded;
  on_message_(message);
}

std::optional<std::span<const std::uint8_t>> FrameDecoder::checked_fields(std::span<const std::uint8_t> body) {
  const std::uint8_t version = body[1];
  if (!key_) {
    if (version != kProtocolVersion) {
      reject(&DecoderCounters::bad_versions, version == kAuthenticatedProtocolVersion
                                                 ? "authenticated frame (version 2) but no link key configured"
                                                 : "unsupported protocol version");
      return std::nullopt;
    }
    return body.subspan(kHeaderBytes);
  }
  if (version == kProtocolVersion) {
    reject(&DecoderCounters::unauthenticated_frames, "frame without a MAC (version 1) on an authenticated link");
    return std::nullopt;
  }
  if (version != kAuthenticatedProtocolVersion) {
    reject(&DecoderCounters::bad_versions, "unsupported protocol version");
    return std::nullopt;
  }
  if (body.size() < kHeaderBytes + kCounterBytes + kFrameMacBytes) {
    reject(&DecoderCounters::truncated_frames, "authenticated frame shorter than its counter and MAC");
    return std::nullopt;
  }
  const std::span<const std::uint8_t> signed_bytes = body.first(body.size() - kFrameMacBytes);
  if (!macs_equal(frame_mac(*key_, signed_bytes), body.last(kFrameMacBytes))) {
    reject(&DecoderCounters::mac_errors, "MAC mismatch: another link key, or a forged frame");
    return std::nullopt;
  }
  std::memcpy(&pending_counter_, signed_bytes.data() + signed_bytes.size() - kCounterBytes, kCounterBytes);
  if (last_counter_ && pending_counter_ <= *last_counter_) {
    reject(&DecoderCounters::replayed_frames, "counter not above the last accepted frame's: a replayed frame");
    return std::nullopt;
  }
  return signed_bytes.subspan(kHeaderBytes, signed_bytes.size() - kHeaderBytes - kCounterBytes);
}

}  // namespace gaitdds::mcu_link

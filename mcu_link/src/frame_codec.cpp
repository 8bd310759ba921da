#include "gaitdds/mcu_link/frame_codec.hpp"

#include <bit>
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
  explicit PayloadWriter(MessageType type) {
    put(static_cast<std::uint8_t>(type));
    put(kProtocolVersion);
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

}  // namespace

std::vector<std::uint8_t> encode_frame(const Message& message) {
  std::vector<std::uint8_t> payload = std::visit(
      [](auto m) {
        PayloadWriter writer(type_of(m));
        Encoder encoder{writer};
        fields(encoder, m);
        return std::move(writer.bytes());
      },
      message);
  const std::uint32_t crc = crc_of(payload);
  const auto offset = payload.size();
  payload.resize(offset + sizeof crc);
  std::memcpy(payload.data() + offset, &crc, sizeof crc);
  std::vector<std::uint8_t> frame = cobs_encode(payload);
  frame.push_back(0);
  return frame;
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
  constexpr std::size_t kHeaderBytes = 2;
  constexpr std::size_t kCrcBytes = 4;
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
  if (body[1] != kProtocolVersion) {
    reject(&DecoderCounters::bad_versions, "unsupported protocol version");
    return;
  }
  const std::span<const std::uint8_t> field_bytes = body.subspan(kHeaderBytes);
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
  ++counters_.frames_decoded;
  on_message_(message);
}

}  // namespace gaitdds::mcu_link

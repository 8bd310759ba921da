#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace gaitdds::service {

// A topic sample as the CDR bytes Fast DDS puts on the wire (with the 4-byte
// encapsulation header), and back: what the recorder stores and replay and
// export read.
template <typename PubSubType, typename T>
[[nodiscard]] std::vector<std::uint8_t> to_cdr(const T& sample) {
  PubSubType type;
  auto* data = const_cast<T*>(&sample);  // the Fast DDS 2.x API takes void*; it does not modify the sample
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) {
    return {};
  }
  return {payload.data, payload.data + payload.length};
}

// False when the bytes are not a valid sample of this type.
template <typename PubSubType, typename T>
[[nodiscard]] bool from_cdr(std::span<const std::uint8_t> bytes, T& sample) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  try {
    return type.deserialize(&payload, &sample);
  } catch (...) {
    return false;  // Fast CDR throws NotEnoughMemoryException on short input
  }
}

}  // namespace gaitdds::service

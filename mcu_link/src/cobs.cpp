#include "gaitdds/mcu_link/cobs.hpp"

namespace gaitdds::mcu_link {

std::vector<std::uint8_t> cobs_encode(std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> out;
  out.reserve(data.size() + data.size() / 254 + 2);
  std::size_t code_index = out.size();
  out.push_back(0);  // placeholder for the first code byte
  std::uint8_t code = 1;
  for (const std::uint8_t byte : data) {
    if (byte != 0) {
      out.push_back(byte);
      ++code;
    }
    if (byte == 0 || code == 0xFF) {
      out[code_index] = code;
      code_index = out.size();
      out.push_back(0);
      code = 1;
    }
  }
  out[code_index] = code;
  return out;
}

std::optional<std::vector<std::uint8_t>> cobs_decode(std::span<const std::uint8_t> encoded) {
  std::vector<std::uint8_t> out;
  out.reserve(encoded.size());
  std::size_t i = 0;
  while (i < encoded.size()) {
    const std::uint8_t code = encoded[i];
    if (code == 0 || i + code > encoded.size()) {
      return std::nullopt;
    }
    for (std::size_t k = 1; k < code; ++k) {
      if (encoded[i + k] == 0) {
        return std::nullopt;
      }
      out.push_back(encoded[i + k]);
    }
    i += code;
    if (code != 0xFF && i < encoded.size()) {
      out.push_back(0);
    }
  }
  return out;
}

}  // namespace gaitdds::mcu_link

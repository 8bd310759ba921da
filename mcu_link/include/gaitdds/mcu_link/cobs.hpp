#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace gaitdds::mcu_link {

// Consistent Overhead Byte Stuffing (Cheshire & Baker, 1999): the encoded
// bytes contain no 0x00, so 0x00 can delimit frames on a byte stream and a
// receiver resynchronises at the next delimiter after any corruption.
// Encoding adds at most one byte per 254 bytes plus one.
[[nodiscard]] std::vector<std::uint8_t> cobs_encode(std::span<const std::uint8_t> data);

// std::nullopt when `encoded` is not valid COBS (a zero byte inside, or a
// code byte pointing past the end).
[[nodiscard]] std::optional<std::vector<std::uint8_t>> cobs_decode(std::span<const std::uint8_t> encoded);

}  // namespace gaitdds::mcu_link

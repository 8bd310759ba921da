#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace gaitdds::core::io {

// CRC-32/ISO-HDLC (the zlib / Ethernet CRC): reflected polynomial 0xEDB88320,
// initial value and final XOR 0xFFFFFFFF. crc32("123456789") = 0xCBF43926.
// Pass a previous result as `crc` to continue over several buffers.
[[nodiscard]] std::uint32_t crc32(std::span<const std::byte> data, std::uint32_t crc = 0);

}  // namespace gaitdds::core::io

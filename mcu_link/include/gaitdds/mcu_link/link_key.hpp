#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>

// The pre-shared key of an authenticated MCU link (protocol version 2,
// docs/mcu-protocol.md#authenticated-frames-version-2) and the MAC it makes.
namespace gaitdds::mcu_link {

// A key file that cannot be used: missing, malformed, or readable by others.
// One line naming the file.
class LinkKeyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kLinkKeyBytes = 32;
inline constexpr std::size_t kFrameMacBytes = 8;
using FrameMac = std::array<std::uint8_t, kFrameMacBytes>;

struct LinkKey {
  std::array<std::uint8_t, kLinkKeyBytes> bytes{};
};

// Reads a key file: 64 hexadecimal digits (e.g. `openssl rand -hex 32`),
// optionally followed by a newline. The file must not be readable by group
// or others. Throws LinkKeyError naming the file.
[[nodiscard]] LinkKey load_link_key(const std::filesystem::path& file);

// HMAC-SHA-256 of `bytes` under `key`, its first 8 bytes.
[[nodiscard]] FrameMac frame_mac(const LinkKey& key, std::span<const std::uint8_t> bytes);

// Constant-time comparison, so that a forger learns nothing from timing.
[[nodiscard]] bool macs_equal(const FrameMac& a, std::span<const std::uint8_t> b);

}  // namespace gaitdds::mcu_link

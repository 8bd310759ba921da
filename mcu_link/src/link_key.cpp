#include "gaitdds/mcu_link/link_key.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <string>

namespace gaitdds::mcu_link {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& why) {
  throw LinkKeyError(file.string() + ": " + why);
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower >= 'a' && lower <= 'f' ? lower - 'a' + 10 : -1;
}

}  // namespace

LinkKey load_link_key(const std::filesystem::path& file) {
  struct stat info {};
  if (::stat(file.c_str(), &info) != 0) {
    fail(file, "MCU link key file not found (make one with: openssl rand -hex 32 > FILE; chmod 600 FILE)");
  }
  if ((info.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    fail(file, "MCU link key file is readable by other users: chmod 600 it");
  }
  std::ifstream in(file);
  if (!in) {
    fail(file, "MCU link key file cannot be read by this user");
  }
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) {
    text.pop_back();
  }
  if (text.size() != 2 * kLinkKeyBytes) {
    fail(file,
         "MCU link key must be 64 hexadecimal digits (32 bytes), got " + std::to_string(text.size()) + " characters");
  }
  LinkKey key;
  for (std::size_t i = 0; i < kLinkKeyBytes; ++i) {
    const int high = hex_value(text[2 * i]);
    const int low = hex_value(text[2 * i + 1]);
    if (high < 0 || low < 0) {
      fail(file, "MCU link key must be 64 hexadecimal digits, found '" + text.substr(2 * i, 2) + "'");
    }
    key.bytes[i] = static_cast<std::uint8_t>(high * 16 + low);
  }
  return key;
}

FrameMac frame_mac(const LinkKey& key, std::span<const std::uint8_t> bytes) {
  std::array<std::uint8_t, EVP_MAX_MD_SIZE> full{};
  unsigned int length = 0;
  HMAC(EVP_sha256(), key.bytes.data(), static_cast<int>(key.bytes.size()), bytes.data(), bytes.size(), full.data(),
       &length);
  FrameMac mac{};
  std::copy_n(full.begin(), mac.size(), mac.begin());
  return mac;
}

bool macs_equal(const FrameMac& a, std::span<const std::uint8_t> b) {
  return b.size() == a.size() && CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

}  // namespace gaitdds::mcu_link

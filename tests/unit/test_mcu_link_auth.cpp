// Authenticated MCU frames (protocol version 2, docs/mcu-protocol.md): the
// documented vectors byte for byte, and what a keyed decoder refuses.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "gaitdds/mcu_link/documented_examples.hpp"
#include "gaitdds/mcu_link/frame_codec.hpp"
#include "gaitdds/mcu_link/link_key.hpp"

using namespace gaitdds::mcu_link;
using Bytes = std::vector<std::uint8_t>;

namespace {

struct Received {
  std::vector<Message> messages;
  FrameDecoder decoder;
  explicit Received(std::optional<LinkKey> key) : decoder([this](const Message& m) { messages.push_back(m); }, key) {}
  void feed(const Bytes& bytes) { decoder.feed(bytes); }
};

std::filesystem::path key_file(const std::string& name, const std::string& text, mode_t mode) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove(path);
  std::ofstream(path) << text;
  ::chmod(path.c_str(), mode);
  return path;
}

}  // namespace

TEST(AuthenticatedFrames, TheDocumentedFramesByteForByte) {
  const Bytes imu = {0x04, 0x01, 0x02, 0x01, 0x0A, 0xFE, 0xFF, 0xFF, 0xFF, 0x14, 0x1A, 0x99, 0xBE,
                     0x1C, 0x01, 0x01, 0x01, 0x02, 0x08, 0x02, 0xF8, 0x01, 0x01, 0x07, 0x80, 0xFF,
                     0x7F, 0xFF, 0xFF, 0x01, 0x01, 0x01, 0x01, 0x10, 0xD2, 0x49, 0x6B, 0x16, 0xCB,
                     0x28, 0x1A, 0xA6, 0xFB, 0xB9, 0x57, 0x77, 0x9A, 0xF9, 0x1A, 0x00};
  const Bytes estimate = {0x03, 0x81, 0x02, 0x02, 0x01, 0x01, 0x02, 0x29, 0x01, 0x01, 0x01, 0x01, 0x03, 0x7D, 0x42,
                          0x01, 0x12, 0xEC, 0xC1, 0x02, 0x0A, 0xD7, 0x23, 0x3C, 0x0A, 0xD7, 0xA3, 0x3C, 0xEC, 0x51,
                          0x78, 0x3F, 0x38, 0x01, 0x01, 0x02, 0x02, 0x01, 0x01, 0x01, 0x10, 0xD2, 0x49, 0x6B, 0x01,
                          0x0D, 0xE9, 0xA8, 0xD1, 0x57, 0x71, 0x2D, 0xBF, 0x5D, 0x39, 0x63, 0x00};
  FrameEncoder encoder(documented::key(), documented::kCounter);
  EXPECT_EQ(encoder.encode(documented::imu()), imu);
  EXPECT_EQ(encoder.encode(documented::estimate()), estimate);

  Received received(documented::key());
  received.feed(imu);
  received.feed(estimate);
  ASSERT_EQ(received.messages.size(), 2U);
  EXPECT_EQ(std::get<ImuSampleMessage>(received.messages[0]), documented::imu());
  EXPECT_EQ(std::get<EstimateMessage>(received.messages[1]), documented::estimate());
  EXPECT_LE(estimate.size(), kMaxEncodedFrameBytes);
}

TEST(AuthenticatedFrames, AKeyedDecoderTakesOnlyFramesOfItsKeyWithAGrowingCounter) {
  LinkKey other = documented::key();
  other.bytes[31] ^= 0x01;
  Received received(documented::key());

  received.feed(encode_frame(documented::imu()));  // version 1: no MAC
  EXPECT_EQ(received.decoder.counters().unauthenticated_frames, 1U);
  received.feed(encode_authenticated_frame(documented::imu(), other, 10));
  EXPECT_EQ(received.decoder.counters().mac_errors, 1U);
  EXPECT_STREQ(received.decoder.last_error(), "MAC mismatch: another link key, or a forged frame");

  const Bytes first = encode_authenticated_frame(documented::imu(), documented::key(), 10);
  received.feed(first);
  received.feed(first);                                                                // replayed
  received.feed(encode_authenticated_frame(documented::imu(), documented::key(), 9));  // older
  EXPECT_EQ(received.decoder.counters().replayed_frames, 2U);
  received.feed(encode_authenticated_frame(documented::imu(), documented::key(), 11));
  EXPECT_EQ(received.messages.size(), 2U);
  EXPECT_EQ(received.decoder.counters().rejected_frames(), 4U);

  Bytes flipped = encode_authenticated_frame(documented::imu(), documented::key(), 12);
  flipped[20] ^= 0x01;  // a bit error is a CRC error, not a MAC error
  received.feed(flipped);
  EXPECT_EQ(received.decoder.counters().crc_errors, 1U);
  EXPECT_EQ(received.decoder.counters().mac_errors, 1U);
}

TEST(AuthenticatedFrames, AnUnkeyedDecoderRefusesThemByVersion) {
  Received received(std::nullopt);
  received.feed(encode_authenticated_frame(documented::imu(), documented::key(), 1));
  EXPECT_TRUE(received.messages.empty());
  EXPECT_EQ(received.decoder.counters().bad_versions, 1U);
  EXPECT_STREQ(received.decoder.last_error(), "authenticated frame (version 2) but no link key configured");
}

TEST(AuthenticatedFrames, ACounterStartsAboveThoseOfEarlierRuns) {
  const std::uint64_t start = FrameEncoder::counter_start_now();
  EXPECT_GT(start >> 32U, 1'700'000'000ULL);  // UTC seconds after 2023
  EXPECT_EQ(start & 0xFFFF'FFFFULL, 0U);
}

TEST(LinkKeyFile, IsReadAsSixtyFourHexDigits) {
  const auto path = key_file("good.key", "000102030405060708090a0b0c0d0e0f101112131415161718191A1B1C1D1E1F\n", 0600);
  EXPECT_EQ(load_link_key(path).bytes, documented::key().bytes);
}

TEST(LinkKeyFile, ProblemsNameTheFile) {
  const auto expect_error = [](const std::filesystem::path& path, const std::string& part) {
    try {
      (void)load_link_key(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const LinkKeyError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
      EXPECT_NE(what.find(part), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  };
  expect_error(std::filesystem::path(testing::TempDir()) / "missing.key", "not found");
  const std::string hex(64, 'a');
  expect_error(key_file("shared.key", hex, 0644), "readable by other users");
  expect_error(key_file("short.key", "abcd", 0600), "64 hexadecimal digits (32 bytes), got 4 characters");
  expect_error(key_file("nothex.key", "zz" + hex.substr(2), 0600), "found 'zz'");
}

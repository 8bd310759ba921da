#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include "gaitdds/core/io/crc32.hpp"
#include "gaitdds/mcu_link/cobs.hpp"
#include "gaitdds/mcu_link/documented_examples.hpp"
#include "gaitdds/mcu_link/frame_codec.hpp"
#include "gaitdds/mcu_link/raw_units.hpp"

using namespace gaitdds::mcu_link;
using Bytes = std::vector<std::uint8_t>;

namespace {

std::vector<Message> decode_all(const Bytes& stream, DecoderCounters* counters = nullptr) {
  std::vector<Message> out;
  FrameDecoder decoder([&](const Message& m) { out.push_back(m); });
  decoder.feed(stream);
  if (counters != nullptr) {
    *counters = decoder.counters();
  }
  return out;
}

}  // namespace

TEST(Cobs, MatchesThePublishedExamplesAndRoundTrips) {
  // Examples from Cheshire & Baker's paper / the COBS Wikipedia page.
  EXPECT_EQ(cobs_encode(Bytes{0x00}), (Bytes{0x01, 0x01}));
  EXPECT_EQ(cobs_encode(Bytes{0x00, 0x00}), (Bytes{0x01, 0x01, 0x01}));
  EXPECT_EQ(cobs_encode(Bytes{0x11, 0x22, 0x00, 0x33}), (Bytes{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(cobs_encode(Bytes{0x11, 0x00, 0x00, 0x00}), (Bytes{0x02, 0x11, 0x01, 0x01, 0x01}));
  Bytes run254(254);
  for (std::size_t i = 0; i < run254.size(); ++i) {
    run254[i] = static_cast<std::uint8_t>(i + 1);
  }
  const Bytes encoded254 = cobs_encode(run254);
  EXPECT_EQ(encoded254.size(), 256U);  // one code byte per 254, plus the trailing one
  EXPECT_EQ(encoded254.front(), 0xFF);

  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 3);  // many zeros
  for (int trial = 0; trial < 200; ++trial) {
    Bytes data(static_cast<std::size_t>(trial * 3));
    for (auto& b : data) {
      b = static_cast<std::uint8_t>(byte(rng));
    }
    const Bytes encoded = cobs_encode(data);
    EXPECT_EQ(std::count(encoded.begin(), encoded.end(), 0), 0);
    EXPECT_EQ(cobs_decode(encoded), data);
  }
}

TEST(Cobs, RejectsCorruptStuffing) {
  EXPECT_FALSE(cobs_decode(Bytes{0x05, 0x11, 0x22}).has_value());  // code points past the end
  EXPECT_FALSE(cobs_decode(Bytes{0x03, 0x00, 0x22}).has_value());  // zero inside
}

TEST(FrameCodec, EveryMessageTypeRoundTrips) {
  const std::vector<Message> messages = {
      documented::imu(),
      FootForceMessage{.device_index = 0, .status = 0, .seq = 7, .mcu_time_us = 35, .force_counts = {0, 1023, 65535}},
      ModeButtonMessage{
          .device_index = 2, .mode = 1, .press_seq = 3, .mcu_time_us = 99, .slope_known = 1, .slope_centideg = -3050},
      documented::estimate()};
  Bytes stream;
  for (const auto& m : messages) {
    const Bytes frame = encode_frame(m);
    EXPECT_EQ(frame.back(), 0);
    EXPECT_EQ(std::count(frame.begin(), frame.end(), 0), 1);
    EXPECT_LE(frame.size(), kMaxEncodedFrameBytes);
    stream.insert(stream.end(), frame.begin(), frame.end());
  }
  DecoderCounters counters;
  EXPECT_EQ(decode_all(stream, &counters), messages);
  EXPECT_EQ(counters.frames_decoded, messages.size());
  EXPECT_EQ(counters.rejected_frames(), 0U);
}

TEST(FrameCodec, TheDocumentedFramesByteForByte) {
  // docs/mcu-protocol.md shows these two frames; firmware authors test against them.
  const Bytes imu = {0x04, 0x01, 0x01, 0x01, 0x0A, 0xFE, 0xFF, 0xFF, 0xFF, 0x14, 0x1A, 0x99,
                     0xBE, 0x1C, 0x01, 0x01, 0x01, 0x02, 0x08, 0x02, 0xF8, 0x01, 0x01, 0x0A,
                     0x80, 0xFF, 0x7F, 0xFF, 0xFF, 0x35, 0xDB, 0x22, 0xF7, 0x00};
  EXPECT_EQ(encode_frame(documented::imu()), imu);
  const Bytes estimate = {0x03, 0x81, 0x01, 0x02, 0x01, 0x01, 0x02, 0x29, 0x01, 0x01, 0x01, 0x01, 0x03, 0x7D,
                          0x42, 0x01, 0x12, 0xEC, 0xC1, 0x02, 0x0A, 0xD7, 0x23, 0x3C, 0x0A, 0xD7, 0xA3, 0x3C,
                          0xEC, 0x51, 0x78, 0x3F, 0x38, 0x01, 0x01, 0x05, 0xB1, 0x58, 0x9E, 0x39, 0x00};
  EXPECT_EQ(encode_frame(documented::estimate()), estimate);
}

TEST(FrameCodec, ArrivesInAnyPieces) {
  const Bytes frame = encode_frame(documented::imu());
  std::vector<Message> out;
  FrameDecoder decoder([&](const Message& m) { out.push_back(m); });
  for (const std::uint8_t b : frame) {
    decoder.feed(std::span(&b, 1));
  }
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(std::get<ImuSampleMessage>(out[0]), documented::imu());
}

TEST(FrameCodec, EveryKindOfBadInputIsCountedAndTheNextFrameStillDecodes) {
  const Bytes good = encode_frame(documented::imu());
  Bytes stream;
  const auto append = [&](const Bytes& b) { stream.insert(stream.end(), b.begin(), b.end()); };

  Bytes flipped = good;
  flipped[10] ^= 0x01;  // CRC error
  append(flipped);
  append(good);
  append(Bytes(good.begin() + 5, good.end()));  // truncated: starts mid-frame
  append(good);
  append(Bytes(200, 0x55));  // garbage without a delimiter
  append(Bytes{0x00});
  append(good);
  append(Bytes{0x07, 0x11, 0x00});  // bad COBS (code past the end)
  append(good);

  EstimateMessage unknown_type_source;
  Bytes unknown = encode_frame(unknown_type_source);
  auto payload = *cobs_decode(std::span(unknown).first(unknown.size() - 1));
  payload[0] = 0x42;  // a type this version does not know, with a correct CRC
  const std::uint32_t crc = gaitdds::core::io::crc32(std::as_bytes(std::span(payload).first(payload.size() - 4)));
  std::memcpy(payload.data() + payload.size() - 4, &crc, 4);
  append(cobs_encode(payload));
  append(Bytes{0x00});
  append(good);

  DecoderCounters c;
  const auto decoded = decode_all(stream, &c);
  EXPECT_EQ(decoded.size(), 5U);
  EXPECT_EQ(c.crc_errors, 1U);
  EXPECT_GE(c.truncated_frames + c.crc_errors + c.cobs_errors, 2U);  // the truncated piece fails one of them
  EXPECT_EQ(c.overlong_frames, 1U);
  EXPECT_EQ(c.unknown_types, 1U);
  EXPECT_GT(c.bytes_discarded, 200U);
}

TEST(RawUnits, CountsToSiAndBackWithinOneCount) {
  const SensorRanges ranges{16.0, 2000.0};
  const gaitdds::core::signal::MountingConfig mounting =
      gaitdds::core::signal::MountingConfig::from_text("-y", "+x", "+z");
  const gaitdds::core::signal::Vec3 acc{1.5, 9.81, -3.0};
  const gaitdds::core::signal::Vec3 gyro{0.2, -4.0, 6.5};
  const auto acc_counts = acc_to_counts(acc, ranges, mounting);
  const auto gyro_counts = gyro_to_counts(gyro, ranges, mounting);
  const ConvertedImu back = convert_imu(acc_counts, gyro_counts, ranges, mounting);
  const double acc_lsb = 16.0 * kStandardGravity_mps2 / 32768.0;
  const double gyro_lsb = 2000.0 * std::numbers::pi / 180.0 / 32768.0;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(back.acc_mps2[i], acc[i], acc_lsb / 2 + 1e-12);
    EXPECT_NEAR(back.gyro_radps[i], gyro[i], gyro_lsb / 2 + 1e-12);
  }
  EXPECT_FALSE(back.acc_saturated);
  // 1 g along +x of the sensor with x proximal: the shank's proximal axis reads +1 g.
  const ConvertedImu g = convert_imu({2048, 0, 0}, {0, 0, 0}, ranges, mounting);
  EXPECT_NEAR(g.acc_mps2[1], kStandardGravity_mps2, 1e-12);
  EXPECT_NEAR(g.acc_mps2[0], 0.0, 1e-12);
}

TEST(RawUnits, FullScaleIsSaturationAndOutOfRangeClamps) {
  const SensorRanges ranges{2.0, 250.0};
  const gaitdds::core::signal::MountingConfig identity;
  const auto counts = acc_to_counts({100.0, -100.0, std::nan("")}, ranges, identity);
  EXPECT_EQ(counts[0], INT16_MAX);
  EXPECT_EQ(counts[1], INT16_MIN);
  EXPECT_EQ(counts[2], 0);
  EXPECT_TRUE(convert_imu(counts, {0, 0, 0}, ranges, identity).acc_saturated);
  EXPECT_TRUE(convert_imu({0, 0, 0}, {0, INT16_MIN, 0}, ranges, identity).gyro_saturated);
}

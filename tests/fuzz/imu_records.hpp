#pragma once

// The estimate-path fuzz target's input: IMU samples as 16-byte records,
// each turned into an MCU frame. A record is
//   u8 seq_step (1: the next sample, 0: a duplicate, more: a gap; 255: restart at 0)
//   u8 status (bit 0: the MCU could not read the IMU)
//   u16 time_step_us (little-endian; 5000 at 200 Hz)
//   i16 acc_counts[3], i16 gyro_counts[3] (little-endian, the sensor's axes)
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "gaitdds/mcu_link/messages.hpp"

namespace gaitdds::fuzz {

inline constexpr std::size_t kRecordBytes = 16;
inline constexpr std::uint8_t kRestart = 255;

struct ImuRecord {
  std::uint8_t seq_step = 1;
  std::uint8_t status = 0;
  std::uint16_t time_step_us = 5000;
  std::array<std::int16_t, 3> acc_counts{};
  std::array<std::int16_t, 3> gyro_counts{};
};

inline std::vector<ImuRecord> parse_records(std::span<const std::uint8_t> bytes) {
  std::vector<ImuRecord> records(bytes.size() / kRecordBytes);
  for (std::size_t r = 0; r < records.size(); ++r) {
    const std::uint8_t* b = bytes.data() + r * kRecordBytes;
    ImuRecord& out = records[r];
    out.seq_step = b[0];
    out.status = b[1];
    out.time_step_us = static_cast<std::uint16_t>(b[2] | (b[3] << 8));
    for (std::size_t axis = 0; axis < 3; ++axis) {
      out.acc_counts[axis] = static_cast<std::int16_t>(b[4 + 2 * axis] | (b[5 + 2 * axis] << 8));
      out.gyro_counts[axis] = static_cast<std::int16_t>(b[10 + 2 * axis] | (b[11 + 2 * axis] << 8));
    }
  }
  return records;
}

inline void append_record(std::vector<std::uint8_t>& bytes, const ImuRecord& r) {
  const auto u16 = [&](std::uint16_t v) {
    bytes.push_back(static_cast<std::uint8_t>(v & 0xFF));
    bytes.push_back(static_cast<std::uint8_t>(v >> 8));
  };
  bytes.push_back(r.seq_step);
  bytes.push_back(r.status);
  u16(r.time_step_us);
  for (const std::int16_t v : r.acc_counts) {
    u16(static_cast<std::uint16_t>(v));
  }
  for (const std::int16_t v : r.gyro_counts) {
    u16(static_cast<std::uint16_t>(v));
  }
}

// The MCU's side: sequence number and clock advanced by each record.
class McuClock {
 public:
  mcu_link::ImuSampleMessage next(const ImuRecord& r) {
    seq_ = r.seq_step == kRestart ? 0 : seq_ + r.seq_step;
    time_us_ += r.time_step_us;
    return {0, r.status, seq_, time_us_, r.acc_counts, r.gyro_counts};
  }

 private:
  std::uint32_t seq_ = 0;
  std::uint64_t time_us_ = 1'000'000;
};

}  // namespace gaitdds::fuzz

#pragma once

#include <cstdint>
#include <numeric>

#include "gaitdds/mcu_link/link_key.hpp"
#include "gaitdds/mcu_link/messages.hpp"

// The example messages and key of docs/mcu-protocol.md ("Example frames"),
// whose frames firmware authors test against byte for byte.
namespace gaitdds::mcu_link::documented {

inline ImuSampleMessage imu() {
  return {.device_index = 1,
          .status = 0,
          .seq = 0xFFFF'FFFEU,
          .mcu_time_us = 123'456'789'012ULL,
          .acc_counts = {2048, -2048, 0},  // 0 bytes inside the payload: COBS must stuff them
          .gyro_counts = {INT16_MIN, INT16_MAX, -1}};
}

inline EstimateMessage estimate() {
  return {.device_index = 0,
          .valid = 1,
          .invalid_reasons = 0,
          .source_seq = 41,
          .phase_percent = 63.25F,
          .slope_deg = -29.5F,
          .mode = 2,
          .mode_probabilities = {0.01F, 0.02F, 0.97F},
          .age_us = 312};
}

// The bytes 0, 1, ..., 31.
inline LinkKey key() {
  LinkKey key;
  std::iota(key.bytes.begin(), key.bytes.end(), std::uint8_t{0});
  return key;
}

// The counter of the authenticated IMU example (the estimate's is one more).
inline constexpr std::uint64_t kCounter = 0x6B49D20000000001ULL;

}  // namespace gaitdds::mcu_link::documented

#pragma once

#include <array>
#include <cstdint>

#include "gaitdds/core/signal/mounting.hpp"

namespace gaitdds::mcu_link {

inline constexpr double kStandardGravity_mps2 = 9.80665;

// Full-scale ranges of one device's IMU: int16 ±32768 counts = ±range.
struct SensorRanges {
  double acc_range_g = 16.0;
  double gyro_range_dps = 2000.0;
};

// One IMU reading in SI units and the shank frame, with saturation noted.
struct ConvertedImu {
  core::signal::Vec3 acc_mps2{};
  core::signal::Vec3 gyro_radps{};
  bool acc_saturated = false;
  bool gyro_saturated = false;
};

// Raw counts in the sensor's axes → SI units in the shank frame. The same
// function serves the bridge and the tests that check its output offline.
[[nodiscard]] ConvertedImu convert_imu(const std::array<std::int16_t, 3>& acc_counts,
                                       const std::array<std::int16_t, 3>& gyro_counts, const SensorRanges& ranges,
                                       const core::signal::MountingConfig& mounting);

// The inverse, rounded and clamped to int16: what a sensor with these ranges
// reports for a shank-frame vector (gait-mcu-sim).
[[nodiscard]] std::array<std::int16_t, 3> acc_to_counts(const core::signal::Vec3& shank_acc_mps2,
                                                        const SensorRanges& ranges,
                                                        const core::signal::MountingConfig& mounting);
[[nodiscard]] std::array<std::int16_t, 3> gyro_to_counts(const core::signal::Vec3& shank_gyro_radps,
                                                         const SensorRanges& ranges,
                                                         const core::signal::MountingConfig& mounting);

}  // namespace gaitdds::mcu_link

#include "gaitdds/mcu_link/raw_units.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gaitdds::mcu_link {
namespace {

constexpr double kFullScaleCounts = 32768.0;

double acc_mps2_per_count(const SensorRanges& r) { return r.acc_range_g * kStandardGravity_mps2 / kFullScaleCounts; }
double gyro_radps_per_count(const SensorRanges& r) {
  return r.gyro_range_dps * std::numbers::pi / 180.0 / kFullScaleCounts;
}

bool at_full_scale(const std::array<std::int16_t, 3>& counts) {
  return std::any_of(counts.begin(), counts.end(), [](std::int16_t c) { return c == INT16_MAX || c == INT16_MIN; });
}

core::signal::Vec3 scaled(const std::array<std::int16_t, 3>& counts, double per_count) {
  return {counts[0] * per_count, counts[1] * per_count, counts[2] * per_count};
}

std::array<std::int16_t, 3> to_counts(const core::signal::Vec3& sensor_vector, double per_count) {
  std::array<std::int16_t, 3> counts{};
  for (std::size_t i = 0; i < 3; ++i) {
    const double c = std::clamp(std::round(sensor_vector[i] / per_count), double{INT16_MIN}, double{INT16_MAX});
    counts[i] = static_cast<std::int16_t>(std::isfinite(c) ? c : 0.0);
  }
  return counts;
}

}  // namespace

ConvertedImu convert_imu(const std::array<std::int16_t, 3>& acc_counts, const std::array<std::int16_t, 3>& gyro_counts,
                         const SensorRanges& ranges, const core::signal::MountingConfig& mounting) {
  ConvertedImu out;
  out.acc_mps2 = mounting.to_shank_frame(scaled(acc_counts, acc_mps2_per_count(ranges)));
  out.gyro_radps = mounting.to_shank_frame(scaled(gyro_counts, gyro_radps_per_count(ranges)));
  out.acc_saturated = at_full_scale(acc_counts);
  out.gyro_saturated = at_full_scale(gyro_counts);
  return out;
}

std::array<std::int16_t, 3> acc_to_counts(const core::signal::Vec3& shank_acc_mps2, const SensorRanges& ranges,
                                          const core::signal::MountingConfig& mounting) {
  return to_counts(mounting.to_sensor_frame(shank_acc_mps2), acc_mps2_per_count(ranges));
}

std::array<std::int16_t, 3> gyro_to_counts(const core::signal::Vec3& shank_gyro_radps, const SensorRanges& ranges,
                                           const core::signal::MountingConfig& mounting) {
  return to_counts(mounting.to_sensor_frame(shank_gyro_radps), gyro_radps_per_count(ranges));
}

}  // namespace gaitdds::mcu_link

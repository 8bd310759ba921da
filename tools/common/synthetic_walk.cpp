#include "synthetic_walk.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace gaitdds::tools {

using core::io::ModeLabel;

namespace {

constexpr double kLiftoffStrideFraction = 0.6;

struct ModeShape {
  double acc_long_amplitude, acc_long_second, acc_ap_offset, gyro_amplitude, gyro_third, gyro_lag_rad, slope_deg;
};

ModeShape shape_of(ModeLabel mode) {
  switch (mode) {
    case ModeLabel::StairAscent:
      return {2.0, 0.8, 1.0, 2.6, 0.3, -1.2, 30.0};
    case ModeLabel::StairDescent:
      return {4.5, 2.0, -1.0, 3.0, 1.1, -0.2, -30.0};
    case ModeLabel::NotWalking:
      return {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    default:
      return {3.0, 1.5, 0.5, 3.5, 0.8, -0.7, 0.0};
  }
}

double phase_label_percent(double stride_fraction) {
  return stride_fraction < kLiftoffStrideFraction
             ? stride_fraction / kLiftoffStrideFraction * 63.0
             : 63.0 + (stride_fraction - kLiftoffStrideFraction) / (1.0 - kLiftoffStrideFraction) * 37.0;
}

}  // namespace

std::vector<core::SagittalSample> SyntheticWalk::generate(double duration_s) const {
  const auto recording = labelled_recording({{ModeLabel::LevelWalking, duration_s}});
  return recording.sagittal();
}

core::io::Recording SyntheticWalk::labelled_recording(const std::vector<std::pair<ModeLabel, double>>& segments) const {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> acc_noise_mps2(0.0, 0.3);
  std::normal_distribution<double> gyro_noise_radps(0.0, 0.05);
  core::io::Recording r;
  r.metadata = {
      "right_shank",         "right", "synthetic", sample_rate_hz, "gaitdds SyntheticWalk seed " + std::to_string(seed),
      core::MountingConfig{}};
  double stride_fraction = 0.0;
  std::size_t n = 0;
  for (const auto& [mode, duration_s] : segments) {
    const ModeShape s = shape_of(mode);
    const auto count = static_cast<std::size_t>(duration_s * sample_rate_hz);
    for (std::size_t k = 0; k < count; ++k, ++n) {
      const double angle = 2.0 * std::numbers::pi * stride_fraction;
      r.time_s.push_back(static_cast<double>(n) / sample_rate_hz);
      r.acc_mps2.push_back(
          {s.acc_ap_offset + 2.0 * std::cos(angle + 1.0) * (s.acc_long_amplitude > 0 ? 1.0 : 0.0) + acc_noise_mps2(rng),
           9.81 + s.acc_long_amplitude * std::sin(angle) + s.acc_long_second * std::sin(2.0 * angle + 0.4) +
               acc_noise_mps2(rng),
           acc_noise_mps2(rng)});
      r.gyro_radps.push_back({gyro_noise_radps(rng), gyro_noise_radps(rng),
                              0.3 * (s.gyro_amplitude > 0 ? 1.0 : 0.0) +
                                  s.gyro_amplitude * std::sin(angle + s.gyro_lag_rad) +
                                  s.gyro_third * std::sin(3.0 * angle) + gyro_noise_radps(rng)});
      const bool walking = mode != ModeLabel::NotWalking;
      r.phase_percent.push_back(walking ? phase_label_percent(stride_fraction)
                                        : std::numeric_limits<double>::quiet_NaN());
      r.slope_deg.push_back(walking ? s.slope_deg : std::numeric_limits<double>::quiet_NaN());
      r.mode.push_back(mode);
      if (walking) {
        stride_fraction = std::fmod(stride_fraction + 1.0 / (stride_s * sample_rate_hz), 1.0);
      }
    }
  }
  return r;
}

}  // namespace gaitdds::tools

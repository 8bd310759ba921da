#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "gaitdds/core/paper_constants.hpp"

namespace gaitdds::core::signal {

// The paper's six features per sample (section II.C), in this order everywhere:
// in the window, in Calibration messages and in model files.
inline constexpr std::size_t kFeatureCount = 6;
enum class Feature : std::size_t {
  AccLongLowpass = 0,  // m/s², low-passed specific force along the shank long axis
  AccApLowpass,        // m/s², low-passed anterior-posterior specific force
  GyroMlLowpass,       // rad/s, low-passed medio-lateral angular rate
  VelLongPseudo,       // pseudo-integrated AccLongLowpass ("pseudo velocity")
  VelApPseudo,         // pseudo-integrated AccApLowpass
  AngleMlPseudo,       // pseudo-integrated GyroMlLowpass ("pseudo angle")
};
inline constexpr std::array<std::string_view, kFeatureCount> kFeatureNames = {
    "acc_long_lp", "acc_ap_lp", "gyro_ml_lp", "vel_long_pseudo", "vel_ap_pseudo", "angle_ml_pseudo"};

using FeatureVector = std::array<double, kFeatureCount>;

// Everything that decides what a feature window contains. Defaults are the
// paper's values; a model file stores the configuration it was trained with.
struct FeatureConfig {
  double sample_rate_hz = paper::kSampleRateHz;
  double lowpass_cutoff_hz = paper::kLowpassCutoffHz;
  double angle_time_constant_s = paper::kAngleTimeConstantS;
  double velocity_time_constant_s = paper::kVelocityTimeConstantS;
  std::size_t window_length_samples = paper::kWindowLengthSamples;

  [[nodiscard]] std::size_t network_input_size() const { return window_length_samples * kFeatureCount; }

  // Throws std::invalid_argument naming the first bad field.
  void validate() const;

  friend bool operator==(const FeatureConfig&, const FeatureConfig&) = default;
};

}  // namespace gaitdds::core::signal

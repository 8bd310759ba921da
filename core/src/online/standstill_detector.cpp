#include "gaitdds/core/online/standstill_detector.hpp"

#include <cmath>
#include <stdexcept>

namespace gaitdds::core::online {

StandstillDetector::StandstillDetector(const StandstillConfig& config, double sample_rate_hz)
    : threshold_radps_(config.gyro_threshold_radps),
      quiet_samples_needed_(static_cast<std::size_t>(std::lround(config.quiet_duration_s * sample_rate_hz))) {
  if (!(config.gyro_threshold_radps > 0.0) || !(config.quiet_duration_s > 0.0)) {
    throw std::invalid_argument("standstill: gyro_threshold_radps and quiet_duration_s must be > 0");
  }
}

bool StandstillDetector::step(double gyro_ml_radps) {
  if (std::abs(gyro_ml_radps) < threshold_radps_) {
    if (quiet_samples_ < quiet_samples_needed_) {
      ++quiet_samples_;
    }
  } else {
    quiet_samples_ = 0;
  }
  return standing();
}

}  // namespace gaitdds::core::online

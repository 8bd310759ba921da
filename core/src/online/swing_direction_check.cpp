#include "gaitdds/core/online/swing_direction_check.hpp"

#include <cmath>
#include <stdexcept>

namespace gaitdds::core::online {

void SwingDirectionConfig::validate() const {
  if (!(moving_threshold_radps > 0.0 && moving_threshold_radps <= 2.0)) {
    throw std::invalid_argument("moving_threshold_radps: must be in (0, 2]");
  }
  if (!(memory_s >= 1.0 && memory_s <= 600.0)) {
    throw std::invalid_argument("memory_s: must be in [1, 600]");
  }
  if (!(min_moving_s > 0.0 && min_moving_s <= memory_s)) {
    throw std::invalid_argument("min_moving_s: must be in (0, memory_s]");
  }
}

SwingDirectionCheck::SwingDirectionCheck(const SwingDirectionConfig& config, double sample_rate_hz)
    : moving_threshold_radps_(config.moving_threshold_radps),
      keep_(std::exp(-1.0 / (config.memory_s * sample_rate_hz))),
      min_moving_samples_(static_cast<std::size_t>(std::lround(config.min_moving_s * sample_rate_hz))) {
  config.validate();
}

void SwingDirectionCheck::step(double gyro_ml_radps) {
  if (!(std::abs(gyro_ml_radps) >= moving_threshold_radps_)) {
    return;
  }
  ++moving_samples_;
  third_moment_ = keep_ * third_moment_ + (1.0 - keep_) * gyro_ml_radps * gyro_ml_radps * gyro_ml_radps;
}

SwingDirectionCheck::Verdict SwingDirectionCheck::verdict() const {
  if (moving_samples_ < min_moving_samples_) {
    return Verdict::Unknown;
  }
  return third_moment_ >= 0.0 ? Verdict::Forward : Verdict::Backward;
}

}  // namespace gaitdds::core::online

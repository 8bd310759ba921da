#include "gaitdds/core/online/standstill_detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gaitdds::core::online {

void StandstillConfig::validate() const {
  if (!(gyro_threshold_radps > 0.0 && gyro_threshold_radps <= 2.0)) {
    throw std::invalid_argument("gyro_threshold_radps: must be in (0, 2]");
  }
  if (!(quiet_duration_s > 0.0 && quiet_duration_s <= 5.0)) {
    throw std::invalid_argument("quiet_duration_s: must be in (0, 5]");
  }
  if (!(min_quiet_s > 0.0 && min_quiet_s <= quiet_duration_s)) {
    throw std::invalid_argument("min_quiet_s: must be in (0, quiet_duration_s]");
  }
  if (!(pause_factor >= 1.0 && pause_factor <= 5.0)) {
    throw std::invalid_argument("pause_factor: must be in [1, 5]");
  }
  if (!(pause_memory_s > 0.0 && pause_memory_s <= 60.0)) {
    throw std::invalid_argument("pause_memory_s: must be in (0, 60]");
  }
}

StandstillDetector::StandstillDetector(const StandstillConfig& config, double sample_rate_hz)
    : threshold_radps_(config.gyro_threshold_radps),
      min_quiet_samples_(config.min_quiet_s * sample_rate_hz),
      max_quiet_samples_(config.quiet_duration_s * sample_rate_hz),
      pause_factor_(config.pause_factor),
      pause_decay_per_sample_(std::exp(-1.0 / (config.pause_memory_s * sample_rate_hz))) {
  config.validate();
}

void StandstillDetector::reset() {
  recent_pause_samples_ = 0.0;
  quiet_samples_ = 0;
  standing_ = false;
}

double StandstillDetector::quiet_samples_needed() const {
  return std::clamp(pause_factor_ * recent_pause_samples_, min_quiet_samples_, max_quiet_samples_);
}

bool StandstillDetector::step(double gyro_ml_radps) {
  recent_pause_samples_ *= pause_decay_per_sample_;
  if (std::abs(gyro_ml_radps) < threshold_radps_) {
    ++quiet_samples_;
    standing_ = standing_ || static_cast<double>(quiet_samples_) >= quiet_samples_needed();
    return standing_;
  }
  // The leg moves again. A pause shorter than the longest wait was part of
  // a stride (walking went on), whatever was declared meanwhile; a longer
  // one was standing and says nothing about this walker's stances.
  const auto pause = static_cast<double>(quiet_samples_);
  if (pause < max_quiet_samples_) {
    recent_pause_samples_ = std::max(recent_pause_samples_, pause);
  }
  quiet_samples_ = 0;
  standing_ = false;
  return standing_;
}

}  // namespace gaitdds::core::online

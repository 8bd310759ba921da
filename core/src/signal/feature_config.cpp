#include "gaitdds/core/signal/feature_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gaitdds::core::signal {

namespace {
void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("feature config: ") + field + " must be a finite value > 0, got " +
                                std::to_string(value));
  }
}
}  // namespace

void FeatureConfig::validate() const {
  require_positive(sample_rate_hz, "sample_rate_hz");
  require_positive(lowpass_cutoff_hz, "lowpass_cutoff_hz");
  require_positive(angle_time_constant_s, "angle_time_constant_s");
  require_positive(velocity_time_constant_s, "velocity_time_constant_s");
  if (lowpass_cutoff_hz >= sample_rate_hz / 2.0) {
    throw std::invalid_argument("feature config: lowpass_cutoff_hz " + std::to_string(lowpass_cutoff_hz) +
                                " must be below the Nyquist frequency " + std::to_string(sample_rate_hz / 2.0));
  }
  if (window_length_samples == 0) {
    throw std::invalid_argument("feature config: window_length_samples must be >= 1");
  }
}

}  // namespace gaitdds::core::signal

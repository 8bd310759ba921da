#include "gaitdds/core/signal/feature_extractor.hpp"

#include <cmath>

namespace gaitdds::core::signal {

bool SagittalSample::is_finite() const {
  return std::isfinite(acc_long_mps2) && std::isfinite(acc_ap_mps2) && std::isfinite(gyro_ml_radps);
}

namespace {
FilterCoefficients lowpass_for(const FeatureConfig& config) {
  config.validate();
  return design_butterworth_lowpass_2nd_order(config.lowpass_cutoff_hz, config.sample_rate_hz);
}
}  // namespace

FeatureExtractor::FeatureExtractor(const FeatureConfig& config)
    : acc_long_lowpass_(lowpass_for(config)),
      acc_ap_lowpass_(acc_long_lowpass_.coefficients()),
      gyro_ml_lowpass_(acc_long_lowpass_.coefficients()),
      vel_long_integrator_(design_pseudo_integrator(config.velocity_time_constant_s, config.sample_rate_hz)),
      vel_ap_integrator_(vel_long_integrator_.coefficients()),
      angle_ml_integrator_(design_pseudo_integrator(config.angle_time_constant_s, config.sample_rate_hz)) {}

void FeatureExtractor::reset() { started_ = false; }

void FeatureExtractor::start_at(const SagittalSample& sample) {
  // The low-pass filters have unit DC gain, so their steady-state output is
  // the sample itself, which is then the integrators' steady-state input.
  acc_long_lowpass_.reset_to_steady_state(sample.acc_long_mps2);
  acc_ap_lowpass_.reset_to_steady_state(sample.acc_ap_mps2);
  gyro_ml_lowpass_.reset_to_steady_state(sample.gyro_ml_radps);
  vel_long_integrator_.reset_to_steady_state(sample.acc_long_mps2);
  vel_ap_integrator_.reset_to_steady_state(sample.acc_ap_mps2);
  angle_ml_integrator_.reset_to_steady_state(sample.gyro_ml_radps);
  started_ = true;
}

std::optional<FeatureVector> FeatureExtractor::step(const SagittalSample& sample) {
  if (!sample.is_finite()) {
    ++rejected_samples_;
    return std::nullopt;
  }
  if (!started_) {
    start_at(sample);
  }
  const double acc_long = acc_long_lowpass_.step(sample.acc_long_mps2);
  const double acc_ap = acc_ap_lowpass_.step(sample.acc_ap_mps2);
  const double gyro_ml = gyro_ml_lowpass_.step(sample.gyro_ml_radps);
  return FeatureVector{acc_long,
                       acc_ap,
                       gyro_ml,
                       vel_long_integrator_.step(acc_long),
                       vel_ap_integrator_.step(acc_ap),
                       angle_ml_integrator_.step(gyro_ml)};
}

}  // namespace gaitdds::core::signal

#include "gaitdds/core/signal/iir_filter.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gaitdds::core::signal {

double FilterCoefficients::dc_gain() const { return (b[0] + b[1] + b[2]) / (a[0] + a[1] + a[2]); }

FilterCoefficients design_butterworth_lowpass_2nd_order(double cutoff_hz, double sample_rate_hz) {
  if (!(sample_rate_hz > 0.0) || !(cutoff_hz > 0.0) || !(cutoff_hz < sample_rate_hz / 2.0)) {
    throw std::invalid_argument("Butterworth low-pass: cutoff " + std::to_string(cutoff_hz) +
                                " Hz must lie in (0, sample_rate/2) for sample rate " + std::to_string(sample_rate_hz) +
                                " Hz");
  }
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
  const double k2 = k * k;
  const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k2);
  FilterCoefficients c;
  c.b = {k2 * norm, 2.0 * k2 * norm, k2 * norm};
  c.a = {1.0, 2.0 * (k2 - 1.0) * norm, (1.0 - std::numbers::sqrt2 * k + k2) * norm};
  return c;
}

FilterCoefficients design_pseudo_integrator(double time_constant_s, double sample_rate_hz) {
  if (!(time_constant_s > 0.0) || !(sample_rate_hz > 0.0)) {
    throw std::invalid_argument("pseudo-integrator: time constant " + std::to_string(time_constant_s) +
                                " s and sample rate " + std::to_string(sample_rate_hz) + " Hz must be > 0");
  }
  // s = (2 fs) (z - 1) / (z + 1) in 1 / (T s + 1).
  const double two_t_fs = 2.0 * time_constant_s * sample_rate_hz;
  const double norm = 1.0 / (two_t_fs + 1.0);
  FilterCoefficients c;
  c.b = {norm, norm, 0.0};
  c.a = {1.0, (1.0 - two_t_fs) * norm, 0.0};
  return c;
}

IirFilter::IirFilter(const FilterCoefficients& coefficients) : coefficients_(coefficients) {
  if (coefficients_.a[0] != 1.0) {
    throw std::invalid_argument("IirFilter: coefficients must be normalised to a0 = 1");
  }
}

void IirFilter::reset_to_zero() {
  state1_ = 0.0;
  state2_ = 0.0;
}

void IirFilter::reset_to_steady_state(double x0) {
  const auto& [b, a] = coefficients_;
  const double y0 = coefficients_.dc_gain() * x0;
  state2_ = b[2] * x0 - a[2] * y0;
  state1_ = y0 - b[0] * x0;
}

double IirFilter::step(double x) {
  const auto& [b, a] = coefficients_;
  const double y = b[0] * x + state1_;
  state1_ = b[1] * x - a[1] * y + state2_;
  state2_ = b[2] * x - a[2] * y;
  return y;
}

}  // namespace gaitdds::core::signal

#pragma once

#include <array>

namespace gaitdds::core::signal {

// Coefficients of a causal IIR filter of order ≤ 2, normalised so that a0 = 1:
//   y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]
// A first-order filter has b2 = a2 = 0.
struct FilterCoefficients {
  std::array<double, 3> b{};
  std::array<double, 3> a{1.0, 0.0, 0.0};

  // Gain at 0 Hz, H(z = 1).
  [[nodiscard]] double dc_gain() const;
};

// 2nd-order Butterworth low-pass by the bilinear transform with frequency
// pre-warping (the design of scipy.signal.butter). Throws std::invalid_argument
// unless 0 < cutoff_hz < sample_rate_hz / 2.
[[nodiscard]] FilterCoefficients design_butterworth_lowpass_2nd_order(double cutoff_hz, double sample_rate_hz);

// The paper's pseudo-integrator G(s) = 1 / (T s + 1), discretised by the
// bilinear transform without pre-warping. Throws std::invalid_argument unless
// time_constant_s > 0 and sample_rate_hz > 0.
[[nodiscard]] FilterCoefficients design_pseudo_integrator(double time_constant_s, double sample_rate_hz);

// Direct form II transposed; one sample in, one sample out, no allocation.
class IirFilter {
 public:
  explicit IirFilter(const FilterCoefficients& coefficients);

  // Zero state: the filter behaves as if every earlier input was 0.
  void reset_to_zero();
  // The state the filter would settle to after a constant input x0 forever:
  // the first output is then dc_gain · x0 and there is no start-up transient.
  // This is how gaitdds starts every filter (online and offline alike).
  void reset_to_steady_state(double x0);

  [[nodiscard]] double step(double x);

  [[nodiscard]] const FilterCoefficients& coefficients() const { return coefficients_; }

 private:
  FilterCoefficients coefficients_;
  double state1_ = 0.0;
  double state2_ = 0.0;
};

}  // namespace gaitdds::core::signal

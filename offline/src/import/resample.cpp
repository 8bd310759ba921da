#include "gaitdds/offline/import/resample.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gaitdds::offline::import {

namespace {

double sinc(double x) {
  if (std::abs(x) < 1e-12) {
    return 1.0;
  }
  const double px = std::numbers::pi * x;
  return std::sin(px) / px;
}

}  // namespace

std::vector<double> resample_lanczos(std::span<const double> input, double rate_in_hz, double rate_out_hz, int lobes) {
  if (!(rate_in_hz > 0.0) || !(rate_out_hz > 0.0) || lobes < 1) {
    throw std::invalid_argument("resample_lanczos: sample rates must be > 0 and lobes >= 1");
  }
  if (input.empty()) {
    return {};
  }
  // Kernel in input samples: cutoff c ≤ 1 (the lower Nyquist of the two rates).
  const double cutoff = std::min(1.0, rate_out_hz / rate_in_hz);
  const double half_width = static_cast<double>(lobes) / cutoff;
  const auto last_input = static_cast<long>(input.size()) - 1;
  const auto outputs =
      static_cast<std::size_t>(std::floor(static_cast<double>(last_input) * rate_out_hz / rate_in_hz + 1e-9)) + 1;
  std::vector<double> output(outputs);
  for (std::size_t k = 0; k < outputs; ++k) {
    const double position = static_cast<double>(k) * rate_in_hz / rate_out_hz;  // in input samples
    const auto first = static_cast<long>(std::floor(position - half_width)) + 1;
    const auto last = static_cast<long>(std::floor(position + half_width));
    double sum = 0.0;
    double weights = 0.0;
    for (long i = first; i <= last; ++i) {
      const double x = (position - static_cast<double>(i)) * cutoff;
      const double w = sinc(x) * sinc(x / static_cast<double>(lobes));
      sum += w * input[static_cast<std::size_t>(std::clamp(i, 0L, last_input))];
      weights += w;
    }
    output[k] = sum / weights;  // NaN in, NaN out
  }
  return output;
}

}  // namespace gaitdds::offline::import

#include "synthetic_walk.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace gaitdds::demo {

std::vector<core::SagittalSample> SyntheticWalk::generate(double duration_s) const {
  const auto count = static_cast<std::size_t>(duration_s * sample_rate_hz);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> acc_noise_mps2(0.0, 0.3);
  std::normal_distribution<double> gyro_noise_radps(0.0, 0.05);
  std::vector<core::SagittalSample> samples(count);
  for (std::size_t n = 0; n < count; ++n) {
    const double stride_angle = 2.0 * std::numbers::pi * static_cast<double>(n) / (sample_rate_hz * stride_s);
    samples[n] = {
        .acc_long_mps2 =
            9.81 + 3.0 * std::sin(stride_angle) + 1.5 * std::sin(2.0 * stride_angle + 0.4) + acc_noise_mps2(rng),
        .acc_ap_mps2 = 0.5 + 2.0 * std::cos(stride_angle + 1.0) + acc_noise_mps2(rng),
        .gyro_ml_radps =
            0.3 + 3.5 * std::sin(stride_angle - 0.7) + 0.8 * std::sin(3.0 * stride_angle) + gyro_noise_radps(rng),
    };
  }
  return samples;
}

}  // namespace gaitdds::demo

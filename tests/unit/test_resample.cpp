#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "gaitdds/offline/import/resample.hpp"

namespace {

using gaitdds::offline::import::resample_lanczos;

constexpr double kHugadbHz = 56.35;
constexpr double kPipelineHz = 200.0;

std::vector<double> sine(double frequency_hz, double rate_hz, double duration_s) {
  std::vector<double> v;
  for (int i = 0; i < static_cast<int>(duration_s * rate_hz); ++i) {
    v.push_back(std::sin(2.0 * std::numbers::pi * frequency_hz * i / rate_hz));
  }
  return v;
}

// Largest error against the true sine away from the ends (where the edge
// samples are repeated).
double interior_error(const std::vector<double>& out, double frequency_hz, double rate_hz) {
  double worst = 0.0;
  for (std::size_t k = 200; k + 200 < out.size(); ++k) {
    const double truth = std::sin(2.0 * std::numbers::pi * frequency_hz * static_cast<double>(k) / rate_hz);
    worst = std::max(worst, std::abs(out[k] - truth));
  }
  return worst;
}

TEST(Resample, AGaitBandSineAt56HzComesOutAt200HzWithinAThousandth) {
  // 2.5 Hz: the strongest harmonics of the shank's angular rate in walking.
  const std::vector<double> in = sine(2.5, kHugadbHz, 30.0);
  const std::vector<double> out = resample_lanczos(in, kHugadbHz, kPipelineHz);
  EXPECT_NEAR(static_cast<double>(out.size()), static_cast<double>(in.size() - 1) * kPipelineHz / kHugadbHz + 1, 1.0);
  const double lanczos = interior_error(out, 2.5, kPipelineHz);
  EXPECT_LT(lanczos, 1e-3);

  // The same with linear interpolation, for scale: the kernel is what buys the accuracy.
  std::vector<double> linear(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double p = static_cast<double>(k) * kHugadbHz / kPipelineHz;
    const auto i = std::min(static_cast<std::size_t>(p), in.size() - 2);
    linear[k] = in[i] + (p - static_cast<double>(i)) * (in[i + 1] - in[i]);
  }
  EXPECT_LT(lanczos * 10.0, interior_error(linear, 2.5, kPipelineHz));
}

TEST(Resample, UpsamplingPassesThroughTheInputSamplesAndKeepsConstants) {
  const std::vector<double> in{0.0, 1.0, -2.0, 3.0, 0.5, 4.0, -1.0};
  const std::vector<double> out = resample_lanczos(in, 50.0, 200.0);
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_NEAR(out[4 * i], in[i], 1e-12) << i;
  }
  for (const double v : resample_lanczos(std::vector<double>(40, 9.81), kHugadbHz, kPipelineHz)) {
    EXPECT_NEAR(v, 9.81, 1e-12);
  }
}

TEST(Resample, DownsamplingRemovesWhatTheNewRateCannotCarry) {
  // 40 Hz at 200 Hz → 50 Hz (Nyquist 25 Hz): must not fold back as 10 Hz.
  const std::vector<double> out = resample_lanczos(sine(40.0, 200.0, 10.0), 200.0, 50.0);
  double peak = 0.0;
  for (std::size_t k = 20; k + 20 < out.size(); ++k) {
    peak = std::max(peak, std::abs(out[k]));
  }
  EXPECT_LT(peak, 0.1);
}

TEST(Resample, AGapStaysAGapAndBadRatesAreRejected) {
  std::vector<double> in(100, 1.0);
  in[50] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> out = resample_lanczos(in, 50.0, 200.0);
  EXPECT_TRUE(std::isnan(out[200]));
  EXPECT_FALSE(std::isnan(out[150]));
  EXPECT_NEAR(out[150], 1.0, 1e-12);
  EXPECT_TRUE(resample_lanczos(std::vector<double>{}, 50.0, 200.0).empty());
  EXPECT_THROW((void)resample_lanczos(in, 0.0, 200.0), std::invalid_argument);
}

}  // namespace

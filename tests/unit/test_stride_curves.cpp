#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "gaitdds/offline/eval/stride_curves.hpp"

namespace {

using namespace gaitdds::offline::eval;

constexpr double kRateHz = 100.0;
constexpr double kStrideS = 1.0;

// A stride-periodic "angular rate" with one clear mid-swing peak per stride.
double periodic_rate(double t_s) {
  const double u = t_s / kStrideS;
  return 5.0 * std::cos(2.0 * std::numbers::pi * u) + 1.0 * std::sin(4.0 * std::numbers::pi * u);
}

std::vector<double> sampled(double duration_s) {
  std::vector<double> v;
  for (int i = 0; i < static_cast<int>(duration_s * kRateHz); ++i) {
    v.push_back(periodic_rate(i / kRateHz));
  }
  return v;
}

TEST(StrideCurves, FindsOneMidswingPeakPerStride) {
  const std::vector<double> rate = sampled(10.5);
  const auto peaks = find_midswing_peaks(rate, kRateHz);
  ASSERT_EQ(peaks.size(), 11U);  // near t = 0.03, 1.03 … 10.03 s
  for (std::size_t k = 1; k < peaks.size(); ++k) {
    EXPECT_NEAR(static_cast<double>(peaks[k] - peaks[k - 1]), kStrideS * kRateHz, 1.0);
  }
}

TEST(StrideCurves, SmallWobblesBelowTheThresholdAreNotPeaks) {
  std::vector<double> rate(500, 0.0);
  for (std::size_t i = 0; i < rate.size(); ++i) {
    rate[i] = 0.5 * std::sin(static_cast<double>(i) * 0.3);
  }
  EXPECT_TRUE(find_midswing_peaks(rate, kRateHz).empty());
}

TEST(StrideCurves, MeanOfAPeriodicSignalIsTheSignalOverOneStride) {
  const std::vector<double> rate = sampled(20.5);
  const auto peaks = find_midswing_peaks(rate, kRateHz);
  StrideAverager averager(1, 101);
  averager.add({rate}, peaks, kRateHz);
  const StrideCurves curves = averager.result();
  EXPECT_EQ(curves.strides, peaks.size() - 1);
  EXPECT_NEAR(curves.mean_stride_s, kStrideS, 0.011);
  const double peak_t = static_cast<double>(peaks.front()) / kRateHz;
  for (std::size_t p = 0; p < 101; ++p) {
    EXPECT_NEAR(curves.mean[0][p], periodic_rate(peak_t + kStrideS * static_cast<double>(p) / 100.0), 0.02)
        << "point " << p;
  }
}

TEST(StrideCurves, StridesWithNaNOrImplausibleDurationAreLeftOut) {
  std::vector<double> rate = sampled(6.5);
  const auto peaks = find_midswing_peaks(rate, kRateHz);
  ASSERT_GE(peaks.size(), 4U);
  rate[peaks[1] + 10] = std::numeric_limits<double>::quiet_NaN();
  StrideAverager averager(1, 51);
  averager.add({rate}, peaks, kRateHz);
  EXPECT_EQ(averager.result().strides, peaks.size() - 2);

  StrideAverager strict(1, 51, 1.2, 1.8);  // every stride here is 1.0 s
  strict.add({rate}, peaks, kRateHz);
  EXPECT_EQ(strict.result().strides, 0U);
  EXPECT_TRUE(strict.result().mean.empty());
}

TEST(StrideCurves, ComparisonReportsShapeAndAmplitudeSeparately) {
  std::vector<double> reference(101);
  std::vector<double> scaled(101);
  std::vector<double> inverted(101);
  for (std::size_t i = 0; i < reference.size(); ++i) {
    reference[i] = std::sin(static_cast<double>(i) * 0.0628);
    scaled[i] = 2.0 * reference[i] + 3.0;
    inverted[i] = -reference[i];
  }
  const CurveComparison same_shape = compare_curves(scaled, reference);
  EXPECT_NEAR(same_shape.correlation, 1.0, 1e-12);
  EXPECT_NEAR(same_shape.amplitude_ratio, 2.0, 1e-12);
  EXPECT_NEAR(compare_curves(inverted, reference).correlation, -1.0, 1e-12);
  EXPECT_THROW((void)compare_curves(std::vector<double>(5), reference), std::invalid_argument);
}

}  // namespace

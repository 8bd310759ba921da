#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include "gaitdds/core/online/output_smoother.hpp"

namespace {

using gaitdds::core::online::OutputSmoother;

std::vector<float> add(OutputSmoother& smoother, std::array<float, 3> outputs) {
  const auto mean = smoother.add(outputs);
  return {mean.begin(), mean.end()};
}

TEST(OutputSmoother, AWindowOfOnePassesTheOutputsUnchanged) {
  OutputSmoother smoother(1, 3);
  EXPECT_EQ(add(smoother, {0.2F, 0.7F, 0.1F}), (std::vector<float>{0.2F, 0.7F, 0.1F}));
  EXPECT_EQ(add(smoother, {0.9F, 0.05F, 0.05F}), (std::vector<float>{0.9F, 0.05F, 0.05F}));
}

TEST(OutputSmoother, AveragesTheLastWindowAndStartsAfreshAfterAReset) {
  OutputSmoother smoother(3, 3);
  EXPECT_EQ(add(smoother, {1.0F, 0.0F, 0.0F}), (std::vector<float>{1.0F, 0.0F, 0.0F}));  // one so far
  EXPECT_EQ(add(smoother, {0.0F, 1.0F, 0.0F}), (std::vector<float>{0.5F, 0.5F, 0.0F}));
  EXPECT_EQ(add(smoother, {0.0F, 1.0F, 0.0F}), (std::vector<float>{1.0F / 3, 2.0F / 3, 0.0F}));
  EXPECT_EQ(add(smoother, {0.0F, 0.0F, 1.0F}), (std::vector<float>{0.0F, 2.0F / 3, 1.0F / 3}));  // the first left
  smoother.reset();
  EXPECT_EQ(add(smoother, {0.0F, 0.0F, 1.0F}), (std::vector<float>{0.0F, 0.0F, 1.0F}));
}

TEST(OutputSmoother, AtACleanChangeTheMostProbableModeFollowsHalfAWindowLater) {
  constexpr std::size_t kWindow = 20;  // 100 ms at 200 Hz
  OutputSmoother smoother(kWindow, 3);
  for (int i = 0; i < 100; ++i) {
    (void)smoother.add(std::array<float, 3>{0.9F, 0.05F, 0.05F});  // level walking
  }
  std::size_t samples_until_ascent = 0;
  for (;; ++samples_until_ascent) {
    const auto mean = smoother.add(std::array<float, 3>{0.05F, 0.9F, 0.05F});  // stair ascent from here
    if (std::max_element(mean.begin(), mean.end()) - mean.begin() == 1) {
      break;
    }
  }
  EXPECT_EQ(samples_until_ascent, kWindow / 2);
}

TEST(OutputSmoother, OutputsBeforeTheFirstAveragedOnePassUnchanged) {
  using gaitdds::core::model::ModelKind;
  using gaitdds::core::online::first_averaged_output;
  OutputSmoother slope_only(2, 3, first_averaged_output(ModelKind::Estimator));  // phase_x, phase_y, slope_deg
  EXPECT_EQ(add(slope_only, {1.0F, 0.0F, 10.0F}), (std::vector<float>{1.0F, 0.0F, 10.0F}));
  EXPECT_EQ(add(slope_only, {0.0F, 1.0F, -4.0F}), (std::vector<float>{0.0F, 1.0F, 3.0F}));
  EXPECT_EQ(first_averaged_output(ModelKind::Classifier), 0U);
}

TEST(OutputSmoother, RefusesAnEmptyWindowAndOutputsOfAnotherSize) {
  EXPECT_THROW(OutputSmoother(0, 3), std::invalid_argument);
  EXPECT_THROW(OutputSmoother(5, 0), std::invalid_argument);
  EXPECT_THROW(OutputSmoother(5, 3, 3), std::invalid_argument);
  OutputSmoother smoother(5, 3);
  EXPECT_THROW((void)smoother.add(std::array<float, 2>{0.5F, 0.5F}), std::invalid_argument);
}

}  // namespace

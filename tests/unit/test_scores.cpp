#include <gtest/gtest.h>

#include <cmath>

#include "gaitdds/offline/eval/scores.hpp"

namespace {

using gaitdds::offline::eval::ScoreAccumulator;

TEST(Scores, SlopeSignCountsOnlyStairSamples) {
  ScoreAccumulator a;
  a.add_slope(30.0, 12.0);   // SA, right sign
  a.add_slope(-30.0, -2.0);  // SD, right sign
  a.add_slope(-30.0, 1.0);   // SD, wrong sign
  a.add_slope(0.0, 5.0);     // LW: no sign to get right
  const auto s = a.scores();
  EXPECT_EQ(s.slope_samples, 4U);
  EXPECT_DOUBLE_EQ(s.slope_mae_deg, (18.0 + 28.0 + 31.0 + 5.0) / 4.0);
  EXPECT_EQ(s.slope_sign_samples, 3U);
  EXPECT_DOUBLE_EQ(s.slope_sign_accuracy, 2.0 / 3.0);

  ScoreAccumulator b;
  b.add_slope(30.0, -1.0);
  b.merge(a);
  EXPECT_EQ(b.scores().slope_sign_samples, 4U);
  EXPECT_DOUBLE_EQ(b.scores().slope_sign_accuracy, 0.5);
  EXPECT_TRUE(std::isnan(ScoreAccumulator{}.scores().slope_sign_accuracy));
}

}  // namespace

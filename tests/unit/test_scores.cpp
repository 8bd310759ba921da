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

TEST(Scores, BalancedAccuracyIsTheMeanRecallOfTheModesPresent) {
  ScoreAccumulator a;
  for (int i = 0; i < 90; ++i) {
    a.add_mode(0, 0);  // LW right
  }
  for (int i = 0; i < 10; ++i) {
    a.add_mode(0, 1);  // LW taken for SA
  }
  a.add_mode(1, 1);
  a.add_mode(1, 2);  // SA: half right; no SD at all
  const auto s = a.scores();
  EXPECT_DOUBLE_EQ(s.recall[0], 0.9);
  EXPECT_DOUBLE_EQ(s.recall[1], 0.5);
  EXPECT_TRUE(std::isnan(s.recall[2]));
  EXPECT_DOUBLE_EQ(s.balanced_accuracy, 0.7);
  EXPECT_DOUBLE_EQ(s.accuracy, 91.0 / 102.0);
  EXPECT_TRUE(std::isnan(ScoreAccumulator{}.scores().balanced_accuracy));
}

TEST(Scores, ModeChangeDelaysArePooledAsMedianAndP90WithTheMissedApart) {
  ScoreAccumulator a;
  for (const double ms : {10.0, 20.0, 30.0, 40.0}) {
    a.add_mode_change(ms);
  }
  ScoreAccumulator b;
  b.add_mode_change(500.0);
  b.add_mode_change(std::nullopt);  // never followed
  b.merge(a);
  const auto s = b.scores();
  EXPECT_EQ(s.mode_changes, 6U);
  EXPECT_EQ(s.mode_changes_missed, 1U);
  EXPECT_DOUBLE_EQ(s.mode_change_delay_median_ms, 30.0);  // of the five timed: 10 20 30 40 500
  EXPECT_DOUBLE_EQ(s.mode_change_delay_p90_ms, 500.0);
  EXPECT_TRUE(std::isnan(ScoreAccumulator{}.scores().mode_change_delay_median_ms));
}

}  // namespace

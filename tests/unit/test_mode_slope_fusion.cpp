#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gaitdds/offline/eval/mode_slope_fusion.hpp"

namespace {

using gaitdds::offline::eval::ModeSlopeAnswer;
using gaitdds::offline::eval::SlopeLikelihood;
using gaitdds::offline::formats::ModeLabel;

ModeSlopeAnswer answer(ModeLabel label, std::array<float, 3> probabilities, float slope_deg, bool near = false) {
  return {label, near, true, probabilities, slope_deg};
}

// Level walking near 0°, ascents near +20°, descents near −20°.
SlopeLikelihood typical_likelihood() {
  SlopeLikelihood likelihood;
  for (int i = 0; i < 100; ++i) {
    const auto jitter = static_cast<float>(i % 5 - 2);
    likelihood.add(ModeLabel::LevelWalking, jitter);
    likelihood.add(ModeLabel::StairAscent, 20.0F + jitter);
    likelihood.add(ModeLabel::StairDescent, -20.0F + jitter);
  }
  return likelihood;
}

TEST(SlopeLikelihood, IsANormalisedHistogramWithNoImpossibleSlope) {
  SlopeLikelihood likelihood;
  likelihood.add(ModeLabel::StairAscent, 20.2F);
  likelihood.add(ModeLabel::StairAscent, 19.8F);
  likelihood.add(ModeLabel::Unlabelled, 20.0F);  // not a gait mode: ignored
  EXPECT_EQ(likelihood.samples(1), 2U);
  EXPECT_EQ(likelihood.samples(0), 0U);
  constexpr double kBins = 2 * SlopeLikelihood::kRangeDeg + 1;
  EXPECT_DOUBLE_EQ(likelihood.log_likelihood(1, 20.0F), std::log(3.0 / (2.0 + kBins)));
  EXPECT_DOUBLE_EQ(likelihood.log_likelihood(1, -40.0F), std::log(1.0 / (2.0 + kBins)));
  EXPECT_DOUBLE_EQ(likelihood.log_likelihood(0, 0.0F), std::log(1.0 / kBins));
  // Beyond the range lands in the end bins; NaN is no evidence for any mode.
  EXPECT_DOUBLE_EQ(likelihood.log_likelihood(1, 500.0F), likelihood.log_likelihood(1, 60.0F));
  EXPECT_DOUBLE_EQ(likelihood.log_likelihood(1, std::nanf("")), std::log(1.0 / kBins));
  EXPECT_DOUBLE_EQ(likelihood.log_likelihood(0, std::nanf("")), likelihood.log_likelihood(1, std::nanf("")));
  likelihood.add(ModeLabel::StairAscent, std::nanf(""));
  EXPECT_EQ(likelihood.samples(1), 2U);

  double total = 0.0;
  for (int deg = -SlopeLikelihood::kRangeDeg; deg <= SlopeLikelihood::kRangeDeg; ++deg) {
    total += std::exp(likelihood.log_likelihood(1, static_cast<float>(deg)));
  }
  EXPECT_NEAR(total, 1.0, 1e-12);

  SlopeLikelihood merged;
  merged.merge(likelihood);
  merged.merge(likelihood);
  EXPECT_EQ(merged.samples(1), 4U);
  EXPECT_DOUBLE_EQ(merged.log_likelihood(1, 20.0F), std::log(5.0 / (4.0 + kBins)));
}

TEST(ModeSlopeFusion, TheSlopeDecidesWhereTheClassifierHesitatesNotWhereItIsSure) {
  const SlopeLikelihood likelihood = typical_likelihood();
  // Unsure between LW and SD; the slope says descent.
  EXPECT_EQ(fused_mode(answer(ModeLabel::StairDescent, {0.5F, 0.1F, 0.4F}, -20.0F), likelihood), 2U);
  // The same classifier answer with a level slope stays level walking.
  EXPECT_EQ(fused_mode(answer(ModeLabel::LevelWalking, {0.5F, 0.1F, 0.4F}, 0.0F), likelihood), 0U);
  // A network's 0 is floored, not impossible: a sure classifier is outvoted
  // only by a slope far more typical of another mode.
  EXPECT_EQ(fused_mode(answer(ModeLabel::StairAscent, {0.0F, 1.0F, 0.0F}, -20.0F), likelihood), 1U);
}

TEST(ModeSlopeFusion, EachSubjectIsDecidedWithTheOtherSubjectsLikelihoodOnly) {
  // Subject A's estimator answers its descents with +20°, as ascents look to
  // B and C: A's own labels must not teach the fusion that +20° is a descent.
  std::vector<ModeSlopeAnswer> a, b, c;
  const std::array<float, 3> unsure_stairs = {0.1F, 0.45F, 0.45F};
  for (int i = 0; i < 500; ++i) {
    a.push_back(answer(ModeLabel::StairDescent, unsure_stairs, 20.0F));
  }
  for (int i = 0; i < 50; ++i) {
    for (auto* subject : {&b, &c}) {
      subject->push_back(answer(ModeLabel::StairAscent, unsure_stairs, 20.0F));
      subject->push_back(answer(ModeLabel::StairDescent, unsure_stairs, -20.0F));
    }
  }
  const auto scores = gaitdds::offline::eval::score_fused_modes_by_subject({a, b, c}, 5.0);
  ASSERT_EQ(scores.size(), 3U);
  EXPECT_DOUBLE_EQ(scores[0].steady.scores().accuracy, 0.0);  // taken for ascents, as B and C teach
  EXPECT_EQ(scores[2].steady.scores().confusion[2][2], 50U);  // its descents, as everyone answers them

  SlopeLikelihood with_own_labels = steady_slope_likelihood(a);
  with_own_labels.merge(steady_slope_likelihood(b));
  with_own_labels.merge(steady_slope_likelihood(c));
  EXPECT_DOUBLE_EQ(score_fused_modes(a, with_own_labels, 5.0).steady.scores().accuracy, 1.0);
}

TEST(ModeSlopeFusion, AnswersNearAModeChangeAreScoredAsTransitionsAndNotLearnt) {
  std::vector<ModeSlopeAnswer> answers = {answer(ModeLabel::StairAscent, {0.2F, 0.6F, 0.2F}, 20.0F),
                                          answer(ModeLabel::StairAscent, {0.2F, 0.6F, 0.2F}, 20.0F, true)};
  EXPECT_EQ(steady_slope_likelihood(answers).samples(1), 1U);
  const auto scores = score_fused_modes(answers, typical_likelihood(), 5.0);
  EXPECT_EQ(scores.steady.scores().mode_samples, 1U);
  EXPECT_EQ(scores.transitions.scores().mode_samples, 1U);
}

}  // namespace

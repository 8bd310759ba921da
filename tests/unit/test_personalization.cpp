#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/offline/personalize/personalization.hpp"
#include "gaitdds/offline/sim/gait_simulator.hpp"

namespace {

using gaitdds::offline::formats::ModeLabel;
using gaitdds::offline::formats::Recording;
namespace personalize = gaitdds::offline::personalize;

constexpr double kRateHz = 200.0;

// A walk of stretches (mode, seconds) with a phase and slope label on every sample.
Recording walk(const std::vector<std::pair<ModeLabel, double>>& stretches) {
  Recording r;
  r.metadata.sample_rate_hz = kRateHz;
  for (const auto& [mode, seconds] : stretches) {
    const auto n = static_cast<std::size_t>(seconds * kRateHz);
    for (std::size_t i = 0; i < n; ++i) {
      r.time_s.push_back(static_cast<double>(r.time_s.size()) / kRateHz);
      r.acc_mps2.push_back({0.1 * static_cast<double>(i), 9.81, 0.0});
      r.gyro_radps.push_back({0.0, 0.0, 0.01 * static_cast<double>(i)});
      r.phase_percent.push_back(std::fmod(static_cast<double>(i), 100.0));
      r.slope_deg.push_back(mode == ModeLabel::StairAscent ? 30.0 : mode == ModeLabel::StairDescent ? -30.0 : 0.0);
      r.mode.push_back(mode);
    }
  }
  return r;
}

bool labelled(const Recording& r, std::size_t i) {
  return r.mode[i] != ModeLabel::Unlabelled || std::isfinite(r.phase_percent[i]) || std::isfinite(r.slope_deg[i]);
}

TEST(SplitWalk, HoldsOutTheEndOfEveryStretchWithAGuardAndKeepsTheSignal) {
  const Recording r = walk({{ModeLabel::NotWalking, 2.0},
                            {ModeLabel::LevelWalking, 20.0},
                            {ModeLabel::StairAscent, 10.0},
                            {ModeLabel::StairDescent, 10.0}});
  constexpr std::size_t kGuard = 60;
  const personalize::WalkSplit split = personalize::split_walk(r, 0.25, kGuard);
  ASSERT_EQ(split.fit.size(), r.size());
  ASSERT_EQ(split.held_out.size(), r.size());
  EXPECT_EQ(split.whole.mode, r.mode);
  std::vector<std::size_t> fit_per_mode(3), held_per_mode(3);
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ(split.fit.gyro_radps[i], r.gyro_radps[i]);
    EXPECT_EQ(split.held_out.acc_mps2[i], r.acc_mps2[i]);
    ASSERT_FALSE(labelled(split.fit, i) && labelled(split.held_out, i)) << "sample " << i << " is in both parts";
    if (r.mode[i] == ModeLabel::NotWalking) {
      EXPECT_FALSE(labelled(split.fit, i) || labelled(split.held_out, i));
      continue;
    }
    // No sample of one part within the guard of a sample of the other.
    if (labelled(split.fit, i)) {
      ++fit_per_mode[static_cast<std::size_t>(r.mode[i])];
      for (std::size_t j = i >= kGuard ? i - kGuard : 0; j < std::min(r.size(), i + kGuard); ++j) {
        ASSERT_FALSE(labelled(split.held_out, j)) << "held-out sample " << j << " within the guard of " << i;
      }
    }
    if (labelled(split.held_out, i)) {
      ++held_per_mode[static_cast<std::size_t>(r.mode[i])];
    }
  }
  // 25 % of each stretch held out, less one guard; the fitted part loses a guard at each end.
  EXPECT_EQ(held_per_mode[0], 1000U - kGuard);
  EXPECT_EQ(held_per_mode[1], 500U - kGuard);
  EXPECT_EQ(held_per_mode[2], 500U - kGuard);
  EXPECT_EQ(fit_per_mode[0], 3000U - 2 * kGuard);
  EXPECT_EQ(fit_per_mode[1], 1500U - 2 * kGuard);
}

TEST(WalkRefusal, NamesWhatTheWalkLacks) {
  const personalize::PersonalizationSettings settings;  // 60 s in all, 10 s of each mode
  const auto refusal = [&](const Recording& r) { return personalize::walk_refusal(r, settings).value_or(""); };
  EXPECT_NE(refusal(walk({{ModeLabel::Unlabelled, 80.0}})).find("no mode labels"), std::string::npos);
  EXPECT_NE(refusal(walk({{ModeLabel::LevelWalking, 20.0}, {ModeLabel::StairAscent, 12.0}}))
                .find("32.0 s of labelled walking and stairs; at least 60 s are needed"),
            std::string::npos);
  EXPECT_NE(
      refusal(walk({{ModeLabel::LevelWalking, 50.0}, {ModeLabel::StairAscent, 15.0}})).find("0.0 s of stair descent"),
      std::string::npos);
  EXPECT_NE(
      refusal(walk({{ModeLabel::LevelWalking, 50.0}, {ModeLabel::StairAscent, 15.0}, {ModeLabel::StairDescent, 5.0}}))
          .find("5.0 s of stair descent"),
      std::string::npos);
  EXPECT_FALSE(
      personalize::walk_refusal(
          walk({{ModeLabel::LevelWalking, 40.0}, {ModeLabel::StairAscent, 10.0}, {ModeLabel::StairDescent, 10.0}}),
          settings)
          .has_value());
}

}  // namespace

namespace {

using gaitdds::core::model::ModelKind;
using gaitdds::offline::eval::Scores;

TEST(ReasonToKeepGeneric, AnEstimatorMustWinOnPhaseAndNotLoseSlope) {
  Scores generic;
  generic.phase_mae_percent = 2.0;
  generic.slope_mae_deg = 3.0;
  Scores personal = generic;
  EXPECT_TRUE(personalize::reason_to_keep_generic(ModelKind::Estimator, generic, personal).has_value());  // a tie
  personal.phase_mae_percent = 1.5;
  EXPECT_FALSE(personalize::reason_to_keep_generic(ModelKind::Estimator, generic, personal).has_value());
  personal.slope_mae_deg = 3.4;
  EXPECT_FALSE(personalize::reason_to_keep_generic(ModelKind::Estimator, generic, personal).has_value());
  personal.slope_mae_deg = 3.6;
  EXPECT_NE(personalize::reason_to_keep_generic(ModelKind::Estimator, generic, personal)->find("slope MAE"),
            std::string::npos);
}

TEST(ReasonToKeepGeneric, AClassifierMustWinOnBalancedAccuracy) {
  Scores generic;
  generic.accuracy = 0.95;
  generic.balanced_accuracy = 0.90;
  Scores personal = generic;
  personal.accuracy = 0.99;  // more level walking right is not enough
  EXPECT_NE(personalize::reason_to_keep_generic(ModelKind::Classifier, generic, personal)->find("balanced"),
            std::string::npos);
  personal.balanced_accuracy = 0.93;
  EXPECT_FALSE(personalize::reason_to_keep_generic(ModelKind::Classifier, generic, personal).has_value());
  personal.balanced_accuracy = std::nan("");  // no held-out mode samples
  EXPECT_TRUE(personalize::reason_to_keep_generic(ModelKind::Classifier, generic, personal).has_value());
}

TEST(PersonalizeNetwork, AWalkWithoutPhaseLabelsLeavesTheEstimatorGenericUntrained) {
  gaitdds::offline::sim::Scenario scenario;
  scenario.segments = {{ModeLabel::NotWalking, 2.0, 30.0},
                       {ModeLabel::LevelWalking, 30.0, 30.0},
                       {ModeLabel::StairAscent, 12.0, 30.0},
                       {ModeLabel::StairDescent, 12.0, 30.0},
                       {ModeLabel::LevelWalking, 20.0, 30.0}};
  const Recording recorded = gaitdds::offline::sim::GaitSimulator(scenario).simulate();
  const personalize::WalkSplit split = personalize::split_walk(recorded, 0.25, 60);
  const std::filesystem::path generic = std::filesystem::path(GAITDDS_MODELS_DIR) / "estimator.model";
  const personalize::NetworkOutcome outcome =
      personalize::personalize_network(generic, split, 0, {}, [](const std::string&) {});
  EXPECT_FALSE(outcome.personalised);
  EXPECT_EQ(outcome.best_epoch, 0U);
  EXPECT_NE(outcome.reason.find("0 phase-labelled strides, fewer than the 20 needed"), std::string::npos);
  EXPECT_EQ(outcome.model.model_id, gaitdds::core::model::load_model(generic).model_id);
  EXPECT_GT(outcome.generic_on_held_out.phase_samples, 0U);  // the generic one is still scored
}

}  // namespace

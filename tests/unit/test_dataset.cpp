#include <gtest/gtest.h>

#include "gaitdds/offline/sim/gait_simulator.hpp"
#include "gaitdds/offline/training/dataset.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;

formats::Recording walk(formats::ModeLabel mode, const std::string& device_id) {
  sim::Scenario scenario;
  scenario.segments = {{formats::ModeLabel::NotWalking, 2.0, 30.0}, {mode, 20.0, 30.0}};
  formats::Recording r = sim::GaitSimulator(scenario).simulate();
  r.metadata.subject = "p1";
  r.metadata.device_id = device_id;
  return r;
}

TEST(SetNormalization, DeviceScopePoolsTheLevelWalkingOfOneSubjectsDevice) {
  const signal::FeatureConfig features;
  const std::vector<formats::Recording> set{walk(formats::ModeLabel::LevelWalking, "shank"),
                                            walk(formats::ModeLabel::StairAscent, "shank")};
  const signal::NormalizationStats own = training::level_walking_normalization(set[0], features, 50, 1000);

  const auto pooled = training::set_normalization(set, features, 50, 1000, training::NormalizationScope::Device);
  ASSERT_EQ(pooled.size(), 2U);
  for (const signal::NormalizationStats& s : pooled) {  // the stairs-only walk is normalised by the level walk
    EXPECT_EQ(s.samples_used, own.samples_used);
    for (std::size_t f = 0; f < own.mean.size(); ++f) {
      EXPECT_DOUBLE_EQ(s.mean[f], own.mean[f]);
      EXPECT_DOUBLE_EQ(s.std[f], own.std[f]);
    }
  }

  try {
    (void)training::set_normalization(set, features, 50, 1000, training::NormalizationScope::Recording);
    FAIL() << "the stairs-only walk has no level walking of its own";
  } catch (const training::SetNormalizationError& e) {
    EXPECT_EQ(e.recording_index, 1U);
    EXPECT_NE(std::string(e.what()).find("subject p1, device shank"), std::string::npos) << e.what();
  }

  const std::vector<formats::Recording> two_devices{set[0], walk(formats::ModeLabel::StairAscent, "other-shank")};
  try {
    (void)training::set_normalization(two_devices, features, 50, 1000, training::NormalizationScope::Device);
    FAIL() << "another device's level walking must not normalise this one";
  } catch (const training::SetNormalizationError& e) {
    EXPECT_EQ(e.recording_index, 1U);
  }
  EXPECT_EQ(training::parse_normalization_scope("device"), training::NormalizationScope::Device);
  EXPECT_FALSE(training::parse_normalization_scope("subject"));
}

}  // namespace

namespace {

TEST(MakeDataset, BalancedModesThinLevelWalkingToTheRarestModeOrWeightEveryMode) {
  const signal::FeatureConfig features;
  std::vector<training::LabelledWindows> set;
  for (const auto& [mode, seconds] :
       {std::pair{formats::ModeLabel::LevelWalking, 40.0}, std::pair{formats::ModeLabel::StairAscent, 10.0},
        std::pair{formats::ModeLabel::StairDescent, 10.0}}) {
    sim::Scenario scenario;
    scenario.segments = {{mode, seconds, 30.0}};
    const formats::Recording r = sim::GaitSimulator(scenario).simulate();
    const auto stats =
        training::level_walking_normalization(walk(formats::ModeLabel::LevelWalking, "shank"), features, 50, 1000);
    set.push_back(training::window_recording(r, features, stats, 50));
  }
  const auto count = [](const gaitdds::offline::training::Dataset& d, Eigen::Index mode) {
    return static_cast<std::size_t>(d.targets.row(mode).sum());
  };
  const auto all = training::make_dataset(model::ModelKind::Classifier, set, false);
  const auto balanced = training::make_dataset(model::ModelKind::Classifier, set, false, training::ModeBalancing::Thin);
  EXPECT_GT(count(all, 0), 3 * count(all, 1));
  const std::size_t rarest = std::min(count(all, 1), count(all, 2));
  for (Eigen::Index m = 0; m < 3; ++m) {
    EXPECT_NEAR(static_cast<double>(count(balanced, m)), static_cast<double>(rarest), 2.0) << m;
  }
  // Weighted: every row kept, each mode's weights summing to the same, mean weight 1.
  const auto weighted =
      training::make_dataset(model::ModelKind::Classifier, set, false, training::ModeBalancing::Weight);
  ASSERT_EQ(weighted.samples(), all.samples());
  ASSERT_EQ(weighted.mask.rows(), 3);
  EXPECT_NEAR(weighted.mask.row(0).mean(), 1.0, 1e-3);  // a float sum over 12 000 samples
  EXPECT_EQ(weighted.mask.row(0), weighted.mask.row(2)) << "one weight per sample, in every row";
  const double per_mode = static_cast<double>(weighted.samples()) / 3.0;
  for (Eigen::Index m = 0; m < 3; ++m) {
    const double mode_weight = (weighted.mask.row(0).array() * weighted.targets.row(m).array()).sum();
    EXPECT_NEAR(mode_weight, per_mode, 1e-2 * per_mode) << m;
  }
  const auto estimator_rows =
      training::make_dataset(model::ModelKind::Estimator, set, false, training::ModeBalancing::Thin).samples();
  EXPECT_EQ(estimator_rows, training::make_dataset(model::ModelKind::Estimator, set, false).samples())
      << "balancing is for the classifier only";
}

}  // namespace

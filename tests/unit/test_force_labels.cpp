#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/offline/labels/force_labels.hpp"
#include "gaitdds/offline/sim/gait_simulator.hpp"

using namespace gaitdds::core;
using namespace gaitdds::offline;
using namespace gaitdds::offline::labels;
using formats::ModeLabel;

namespace {

// 200 Hz: contact of `stance` samples, swing of `swing` samples, repeated, with noise.
std::vector<double> square_force(std::size_t strides, std::size_t stance, std::size_t swing, double noise) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, noise);
  std::vector<double> f;
  for (std::size_t s = 0; s < strides; ++s) {
    for (std::size_t i = 0; i < swing; ++i) {
      f.push_back(std::abs(n(rng)));
    }
    for (std::size_t i = 0; i < stance; ++i) {
      f.push_back(800.0 + n(rng));
    }
  }
  return f;
}

formats::Recording simulated(const std::vector<sim::Segment>& segments, double stride_s, std::uint64_t seed,
                             double noise_scale = 1.0) {
  sim::Scenario s;
  s.segments = segments;
  s.subject.stride_s = stride_s;
  s.seed = seed;
  s.sensor.acc_noise_mps2 *= noise_scale;
  s.sensor.gyro_noise_radps *= noise_scale;
  return sim::GaitSimulator(s).simulate();
}

}  // namespace

TEST(ForceLabels, AutomaticThresholdSitsAboveTheSwingNoise) {
  const auto f = square_force(20, 120, 80, 4.0);
  const double threshold = automatic_threshold(f);
  EXPECT_GT(threshold, 15.0) << "5 sigma above a |N(0, 4)| floor";
  EXPECT_LT(threshold, 100.0);
}

TEST(ForceLabels, EventsAtTheCrossings) {
  const auto f = square_force(10, 120, 80, 4.0);
  ForceLabelOptions options;
  const ContactEvents events = detect_contact_events(f, 200.0, options);
  ASSERT_EQ(events.touchdowns.size(), 10U);
  ASSERT_EQ(events.liftoffs.size(), 9U);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(events.touchdowns[k], k * 200 + 80);
  }
  EXPECT_EQ(events.liftoffs[0], 200U);
}

TEST(ForceLabels, ChatterShorterThanTheMinimumMakesNoEvents) {
  auto f = square_force(6, 120, 80, 1.0);
  f[30] = 900.0;     // a 5 ms spike in swing
  f[80 + 60] = 0.0;  // a 5 ms dropout in stance
  f[80 + 61] = 0.0;
  const ContactEvents events = detect_contact_events(f, 200.0, ForceLabelOptions{});
  EXPECT_EQ(events.touchdowns.size(), 6U);
  EXPECT_EQ(events.liftoffs.size(), 5U);
}

TEST(ForceLabels, PhaseFromForceSensorsMatchesTheSimulatorsExactLabels) {
  const formats::Recording r = simulated({{ModeLabel::NotWalking, 3.0, 30.0},
                                          {ModeLabel::LevelWalking, 20.0, 30.0},
                                          {ModeLabel::StairAscent, 15.0, 30.0},
                                          {ModeLabel::StairDescent, 15.0, 30.0},
                                          {ModeLabel::LevelWalking, 10.0, 30.0}},
                                         1.1, 7);
  const PhaseLabelling labelled = label_gait_phase(r, ForceLabelOptions{});
  double error_sum = 0.0;
  std::size_t compared = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isnan(labelled.phase_percent[i]) && !std::isnan(r.phase_percent[i])) {
      error_sum += signal::circular_phase_error(labelled.phase_percent[i], r.phase_percent[i]);
      ++compared;
    }
  }
  ASSERT_GT(compared, r.size() / 2);
  const double mae = error_sum / static_cast<double>(compared);
  RecordProperty("phase_mae_percent", std::to_string(mae));
  EXPECT_LT(mae, 1.0) << "force-derived vs exact gait phase, %";  // measured 0.30 %
  EXPECT_GE(labelled.strides_kept, 50U);
}

TEST(ForceLabels, StrideCleaningRemovesTooLongTooShortAndStillStrides) {
  ForceLabelOptions options;
  const PhaseLabelling slow = label_gait_phase(simulated({{ModeLabel::LevelWalking, 16.0, 30.0}}, 1.6, 1), options);
  EXPECT_EQ(slow.strides_kept, 0U);
  EXPECT_GT(slow.removed_too_long, 5U);
  const PhaseLabelling fast = label_gait_phase(simulated({{ModeLabel::LevelWalking, 14.0, 30.0}}, 0.7, 1), options);
  EXPECT_EQ(fast.strides_kept, 0U);
  EXPECT_GT(fast.removed_too_short, 5U);

  // Stepping in place: loading and unloading the foot without moving the shank.
  // The paper's criteria (1 °/s, 0.1 m/s²) only catch a truly still shank, so
  // the sensor noise here is a fifth of the default (peak noise < 0.3 °/s).
  formats::Recording still = simulated({{ModeLabel::NotWalking, 10.0, 30.0}}, 1.1, 1, 0.2);
  const auto stepping = square_force(8, 130, 90, 2.0);
  std::copy_n(stepping.begin(), std::min(stepping.size(), still.size()), still.heel_force.begin());
  const PhaseLabelling in_place = label_gait_phase(still, options);
  EXPECT_EQ(in_place.strides_kept, 0U);
  EXPECT_GT(in_place.removed_no_rotation, 3U);
}

TEST(ForceLabels, NeedsForceSensorsAndGivesSlopeLabels) {
  formats::Recording r = simulated({{ModeLabel::LevelWalking, 5.0, 30.0}}, 1.1, 1);
  r.heel_force.clear();
  r.ball_force.clear();
  r.toe_force.clear();
  EXPECT_THROW((void)label_gait_phase(r, ForceLabelOptions{}), std::invalid_argument);
  const auto slopes = slope_labels_from_modes(
      {ModeLabel::LevelWalking, ModeLabel::StairAscent, ModeLabel::StairDescent, ModeLabel::NotWalking}, 26.0);
  EXPECT_EQ(slopes[0], 0.0);
  EXPECT_EQ(slopes[1], 26.0);
  EXPECT_EQ(slopes[2], -26.0);
  EXPECT_TRUE(std::isnan(slopes[3]));
}

TEST(ForceLabels, ModeLabelsFromTheButtonHoldUntilTheNextPress) {
  using M = ModeLabel;
  const std::vector<M> button{M::Unlabelled, M::LevelWalking, M::Unlabelled, M::StairAscent, M::Unlabelled};
  const std::vector<M> expected{M::Unlabelled, M::LevelWalking, M::LevelWalking, M::StairAscent, M::StairAscent};
  EXPECT_EQ(mode_labels_from_button(button), expected);

  // On a simulated walk the button labels equal the truth more than a second away from every change.
  sim::Scenario s;
  s.segments = {{M::LevelWalking, 15.0, 30.0}, {M::StairAscent, 15.0, 30.0}, {M::LevelWalking, 15.0, 30.0}};
  const formats::Recording r = sim::GaitSimulator(s).simulate();
  const std::vector<M> from_button = mode_labels_from_button(r.button);
  std::size_t disagreements = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    disagreements += from_button[i] != r.mode[i] ? 1U : 0U;
  }
  EXPECT_GT(disagreements, 0U) << "a human presses early or late";
  EXPECT_LT(disagreements, 3U * 200U) << "but within 0.8 s of each of the 3 presses";
}

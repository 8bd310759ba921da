#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gaitdds/core/online/device_pipeline.hpp"
#include "gaitdds/core/online/sample_rate_monitor.hpp"
#include "gaitdds/offline/sim/scenarios.hpp"

using namespace gaitdds::core;
using namespace gaitdds::offline;
using namespace gaitdds::core::online;

namespace {

signal::NormalizationStats plausible_stats() {
  signal::NormalizationStats stats;
  stats.mean = {9.81, 0.0, 0.0, 9.81, 0.0, 0.0};
  stats.std = {3.0, 2.0, 2.5, 0.5, 0.4, 0.3};
  stats.samples_used = 1000;
  return stats;
}

const formats::Recording& transitions_walk() {
  static const formats::Recording walk = sim::GaitSimulator(sim::named_scenario("transitions", 3)).simulate();
  return walk;
}

signal::SagittalSample sample_at(const formats::Recording& r, std::size_t i) {
  return {r.acc_mps2[i][1], r.acc_mps2[i][0], r.gyro_radps[i][2]};
}

std::vector<float> window_of(const DevicePipeline& p) {
  std::vector<float> w(p.window().flattened_size());
  p.window().copy_flattened(w);
  return w;
}

}  // namespace

TEST(SequenceTracker, FollowsWrapAroundGapsDuplicatesAndRestarts) {
  SequenceTracker t(200);
  EXPECT_EQ(t.next(0xFFFF'FFFEU).kind, SequenceStep::Kind::First);
  EXPECT_EQ(t.next(0xFFFF'FFFFU).kind, SequenceStep::Kind::InOrder);
  EXPECT_EQ(t.next(0U).kind, SequenceStep::Kind::InOrder);  // wrap-around is not a gap
  const SequenceStep gap = t.next(4U);
  EXPECT_EQ(gap.kind, SequenceStep::Kind::Gap);
  EXPECT_EQ(gap.missing, 3U);
  EXPECT_EQ(t.next(4U).kind, SequenceStep::Kind::Duplicate);
  EXPECT_EQ(t.next(2U).kind, SequenceStep::Kind::Duplicate);  // late, already given up on
  EXPECT_EQ(t.last(), 4U);
  EXPECT_EQ(t.next(0xFFFF'0000U).kind, SequenceStep::Kind::Restart);  // far back: the MCU counts afresh
  EXPECT_EQ(t.next(0xFFFF'0001U).kind, SequenceStep::Kind::InOrder);
}

TEST(StandstillDetector, StandingIsDetectedAndWalkingNever) {
  const formats::Recording& walk = transitions_walk();
  StandstillDetector walking(StandstillConfig{}, 200.0);
  std::size_t standing_samples = 0;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    standing_samples += walking.step(walk.gyro_radps[i][2]) ? 1U : 0U;
  }
  EXPECT_EQ(standing_samples, 0U) << "level walking and stairs were taken for standing";

  sim::Scenario stand = sim::named_scenario("demo", 3);
  const formats::Recording demo = sim::GaitSimulator(stand).simulate();
  StandstillDetector detector(StandstillConfig{}, 200.0);
  std::size_t detected_in_first_3_s = 0;
  for (std::size_t i = 0; i < 600; ++i) {
    detected_in_first_3_s += detector.step(demo.gyro_radps[i][2]) ? 1U : 0U;
  }
  // The demo starts with 3 s standing: no walking seen yet, so detected
  // after the shortest quiet stretch (0.2 s).
  EXPECT_GE(detected_in_first_3_s, 600U - 45U);
}

// A synthetic walker: each stride a stance pause of `pause_s` at 0.1 rad/s,
// then `swing_s` of swinging at 4 rad/s.
std::size_t standing_samples_while_walking(StandstillDetector& detector, double swing_s, double pause_s, int strides) {
  std::size_t standing = 0;
  for (int s = 0; s < strides; ++s) {
    for (int i = 0; i < static_cast<int>(pause_s * 200.0); ++i) {
      standing += detector.step(0.1) ? 1U : 0U;
    }
    for (int i = 0; i < static_cast<int>(swing_s * 200.0); ++i) {
      standing += detector.step(4.0) ? 1U : 0U;
    }
  }
  return standing;
}

std::size_t samples_until_standing(StandstillDetector& detector) {
  std::size_t n = 0;
  while (!detector.step(0.05)) {
    ++n;
  }
  return n + 1;
}

TEST(StandstillDetector, WaitsLongerThanThisWalkersOwnStancePausesButNeverLongerThanTheLimit) {
  StandstillDetector brisk(StandstillConfig{}, 200.0);
  EXPECT_EQ(standing_samples_while_walking(brisk, 0.8, 0.1, 20), 0U);
  EXPECT_EQ(samples_until_standing(brisk), 40U) << "0.1 s pauses: 0.2 s (the shortest wait) after the last stride";

  StandstillDetector slow(StandstillConfig{}, 200.0);
  const std::size_t lost_while_learning = standing_samples_while_walking(slow, 1.2, 0.35, 1);
  EXPECT_GT(lost_while_learning, 0U) << "the first long pause is longer than any seen before";
  EXPECT_EQ(standing_samples_while_walking(slow, 1.2, 0.35, 20), 0U) << "then each pause is expected";
  const std::size_t wait = samples_until_standing(slow);
  EXPECT_GT(wait, 70U);
  EXPECT_LE(wait, 120U) << "never longer than quiet_duration_s (0.6 s)";

  StandstillDetector stood(StandstillConfig{}, 200.0);
  (void)standing_samples_while_walking(stood, 0.8, 0.1, 5);
  (void)standing_samples_while_walking(stood, 0.8, 3.0, 1);  // stood for 3 s: not a stance pause
  EXPECT_EQ(samples_until_standing(stood), 40U);
}

TEST(StandstillDetector, SettingsThatAreNotSaneAreRefusedByName) {
  StandstillConfig config;
  config.min_quiet_s = 0.8;  // longer than quiet_duration_s
  try {
    config.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "min_quiet_s: must be in (0, quiet_duration_s]");
  }
  config = {};
  config.pause_factor = 0.5;
  EXPECT_THROW(StandstillDetector(config, 200.0), std::invalid_argument);
}

TEST(DevicePipeline, WithoutGapsItProducesTheSameWindowsAsBatchPreprocessing) {
  const formats::Recording& walk = transitions_walk();
  const signal::NormalizationStats stats = plausible_stats();
  DevicePipelineConfig config;
  DevicePipeline pipeline(config);
  pipeline.set_calibration(stats);
  const signal::WindowBatch batch = signal::build_windows(config.features, stats, walk.sagittal());
  std::size_t row = 0;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const DeviceStepResult r = pipeline.step({static_cast<std::uint32_t>(i), sample_at(walk, i), false});
    ASSERT_EQ(r.window_ready, row < batch.rows() && batch.sample_indices[row] == i) << i;
    if (r.window_ready) {
      const auto expected = batch.row(row++);
      ASSERT_EQ(window_of(pipeline), std::vector<float>(expected.begin(), expected.end())) << i;
      // The walk starts mid-stride: not valid before the integrators settle (3 s).
      EXPECT_EQ(r.readiness, i + 1 >= 600 ? Readiness::Valid : Readiness::InputGap) << i;
    } else {
      EXPECT_EQ(r.readiness, Readiness::InputGap);
    }
  }
  EXPECT_EQ(row, batch.rows());
}

TEST(DevicePipeline, ShortGapsAreBridgedAndLongGapsRestartTheWindow) {
  const formats::Recording& walk = transitions_walk();
  DevicePipelineConfig config;
  config.max_bridged_gap_samples = 4;
  config.restart_settle_s = 0.0;  // the gap handling alone (settling: the next test)
  DevicePipeline pipeline(config);
  pipeline.set_calibration(plausible_stats());
  const std::uint32_t o = 400;  // 2 s in: the swing direction is known (its own test below)
  for (std::uint32_t i = 0; i < o; ++i) {
    pipeline.step({i, sample_at(walk, i), false});
  }
  // Three samples lost: bridged, the window stays full.
  DeviceStepResult r = pipeline.step({o + 3, sample_at(walk, o + 3), false});
  EXPECT_EQ(r.missing_before, 3U);
  EXPECT_TRUE(r.gap_bridged);
  EXPECT_EQ(r.readiness, Readiness::Valid);
  // Rows before the gap are untouched; the interpolated rows and the new
  // sample stay close to what the lost samples would have given.
  DevicePipeline reference(config);
  reference.set_calibration(plausible_stats());
  for (std::uint32_t i = 0; i <= o + 3; ++i) {
    reference.step({i, sample_at(walk, i), false});
  }
  const auto bridged = window_of(pipeline);
  const auto truth = window_of(reference);
  const std::size_t untouched = (60 - 4) * signal::kFeatureCount;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (k < untouched) {
      ASSERT_EQ(bridged[k], truth[k]) << k;
    } else {
      EXPECT_NEAR(bridged[k], truth[k], 0.15F) << k;  // z-scores; the signal spans about ±3
    }
  }
  // Ten lost: the window restarts and refills.
  r = pipeline.step({o + 14, sample_at(walk, o + 14), false});
  EXPECT_EQ(r.missing_before, 10U);
  EXPECT_FALSE(r.gap_bridged);
  EXPECT_EQ(r.readiness, Readiness::InputGap);
  for (std::uint32_t i = o + 15; i < o + 14 + 59; ++i) {
    EXPECT_EQ(pipeline.step({i, sample_at(walk, i), false}).readiness, Readiness::InputGap) << i;
  }
  EXPECT_EQ(pipeline.step({o + 73, sample_at(walk, o + 73), false}).readiness, Readiness::Valid);
  EXPECT_EQ(pipeline.counters().gaps, 2U);
  EXPECT_EQ(pipeline.counters().missing_samples, 13U);
  EXPECT_EQ(pipeline.counters().bridged_samples, 3U);
  EXPECT_EQ(pipeline.counters().window_restarts, 1U);
}

TEST(DevicePipeline, AfterARestartMidWalkNothingIsValidUntilTheIntegratorsSettle) {
  const formats::Recording& walk = transitions_walk();
  DevicePipelineConfig config;
  DevicePipeline pipeline(config);
  pipeline.set_calibration(plausible_stats());
  std::uint32_t i = 0;
  for (; i < 1000; ++i) {
    pipeline.step({i, sample_at(walk, i), false});
  }
  EXPECT_EQ(pipeline.step({i, sample_at(walk, i), false}).readiness, Readiness::Valid);
  // A 2 s gap mid-walk (a cut cable): the window refills in 60 samples, but
  // the pseudo-integrators start from rest mid-stride.
  i += 401;
  std::size_t first_valid = 0;
  for (std::size_t k = 0; k < 700; ++k, ++i) {
    const DeviceStepResult r = pipeline.step({i, sample_at(walk, i), false});
    if (r.readiness == Readiness::Valid && first_valid == 0) {
      first_valid = k;
    }
    if (k >= 60 && k < 599) {
      ASSERT_TRUE(r.window_ready) << k;
      ASSERT_EQ(r.readiness, Readiness::InputGap) << k;
    }
  }
  EXPECT_EQ(first_valid, 599U) << "valid again after 3 s (600 samples, counting the first one)";

  // Starting from standing, rest is the right state: valid as soon as walking.
  const formats::Recording demo = sim::GaitSimulator(sim::named_scenario("demo", 3)).simulate();
  DevicePipeline from_standing(config);
  from_standing.set_calibration(plausible_stats());
  std::size_t first_walking_valid = 0;
  for (std::uint32_t k = 0; k < demo.size() && first_walking_valid == 0; ++k) {
    if (from_standing.step({k, sample_at(demo, k), false}).readiness == Readiness::Valid) {
      first_walking_valid = k;
    }
  }
  EXPECT_GT(first_walking_valid, 600U) << "3 s standing first";
  EXPECT_LT(first_walking_valid, 600U + 200U) << "then valid within a second of walking, not 3 s later";
}

// The walk as a sensor turned 180° about the shank's long axis sees it:
// anterior and sagittal rate mirrored.
signal::SagittalSample mirrored(const formats::Recording& walk, std::size_t i) {
  signal::SagittalSample s = sample_at(walk, i);
  s.acc_ap_mps2 = -s.acc_ap_mps2;
  s.gyro_ml_radps = -s.gyro_ml_radps;
  return s;
}

TEST(DevicePipeline, ASensorThatSeesTheSwingBackwardsIsAFaultAfterOneSecondOfMovement) {
  const formats::Recording& walk = transitions_walk();
  DevicePipeline upright(DevicePipelineConfig{});
  DevicePipeline turned(DevicePipelineConfig{});
  upright.set_calibration(plausible_stats());
  turned.set_calibration(plausible_stats());
  std::size_t upright_backwards = 0, turned_valid = 0, turned_backwards = 0;
  for (std::uint32_t i = 0; i < walk.size(); ++i) {
    upright_backwards += upright.step({i, sample_at(walk, i), false}).swinging_backwards ? 1U : 0U;
    const DeviceStepResult r = turned.step({i, mirrored(walk, i), false});
    turned_valid += r.readiness == Readiness::Valid ? 1U : 0U;
    if (r.swinging_backwards) {
      EXPECT_EQ(r.readiness, Readiness::Fault);
      ++turned_backwards;
    }
  }
  EXPECT_EQ(upright_backwards, 0U) << "level walking and stairs, all forward";
  EXPECT_LT(turned_valid, 400U) << "valid at most in the first second of movement, before there is a verdict";
  EXPECT_GT(turned_backwards, walk.size() - 1200U) << "a Fault from then on";
}

TEST(SwingDirectionCheck, SettingsThatAreNotSaneAreRefusedByName) {
  SwingDirectionConfig config;
  config.min_moving_s = 20.0;  // longer than its memory
  try {
    config.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "min_moving_s: must be in (0, memory_s]");
  }
}

TEST(DevicePipeline, InvalidAndDuplicateSamplesAreFaultsThatDoNotTouchTheState) {
  const formats::Recording& walk = transitions_walk();
  DevicePipeline pipeline(DevicePipelineConfig{});
  pipeline.set_calibration(plausible_stats());
  for (std::uint32_t i = 0; i < 100; ++i) {
    pipeline.step({i, sample_at(walk, i), false});
  }
  const auto before = window_of(pipeline);
  EXPECT_EQ(pipeline.step({99, sample_at(walk, 99), false}).readiness, Readiness::Fault);  // duplicate
  EXPECT_EQ(window_of(pipeline), before);
  signal::SagittalSample nan_sample = sample_at(walk, 100);
  nan_sample.acc_ap_mps2 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(pipeline.step({100, nan_sample, false}).readiness, Readiness::Fault);
  EXPECT_EQ(pipeline.step({101, sample_at(walk, 101), true}).readiness, Readiness::Fault);      // flagged by the bridge
  EXPECT_EQ(pipeline.step({102, sample_at(walk, 102), false}).readiness, Readiness::InputGap);  // refilling
  EXPECT_EQ(pipeline.counters().duplicates, 1U);
  EXPECT_EQ(pipeline.counters().invalid_samples, 2U);
}

TEST(DevicePipeline, CalibratesOnlineFromLevelWalkingOnly) {
  const formats::Recording& walk = transitions_walk();
  DevicePipelineConfig config;
  config.online_calibration_walking_s = 4.0;  // 800 samples
  config.online_calibration_settle_samples = 0;
  DevicePipeline pipeline(config);
  pipeline.start_online_calibration();
  signal::NormalizationAccumulator expected;
  signal::FeatureExtractor extractor(config.features);
  std::size_t completed_at = 0;
  for (std::size_t i = 0; i < walk.size() && completed_at == 0; ++i) {
    const bool level = walk.mode[i] == formats::ModeLabel::LevelWalking;
    pipeline.set_mode_is_level(level);
    const auto features = extractor.step(sample_at(walk, i));
    if (level) {
      expected.add(*features);
    }
    const DeviceStepResult r = pipeline.step({static_cast<std::uint32_t>(i), sample_at(walk, i), false});
    if (r.calibration_completed) {
      completed_at = i;
    } else {
      EXPECT_EQ(r.readiness, Readiness::Calibrating);
    }
  }
  ASSERT_GT(completed_at, 0U);
  const signal::NormalizationStats stats = *pipeline.calibration();
  const signal::NormalizationStats reference = expected.finish(800);
  EXPECT_EQ(stats.samples_used, 800U);
  for (std::size_t f = 0; f < signal::kFeatureCount; ++f) {
    EXPECT_DOUBLE_EQ(stats.mean[f], reference.mean[f]);
    EXPECT_DOUBLE_EQ(stats.std[f], reference.std[f]);
  }
  EXPECT_FALSE(pipeline.calibrating_online());
}

TEST(DevicePipeline, OnlineCalibrationLeavesOutTheFirstSamplesAfterALabelChange) {
  const formats::Recording& walk = transitions_walk();
  const auto completion_sample = [&](std::size_t settle) {
    DevicePipelineConfig config;
    config.online_calibration_walking_s = 2.0;
    config.online_calibration_settle_samples = settle;
    DevicePipeline pipeline(config);
    pipeline.start_online_calibration();
    pipeline.set_mode_is_level(true);  // the walk starts with 6 s of level walking
    for (std::size_t i = 0; i < walk.size(); ++i) {
      if (pipeline.step({static_cast<std::uint32_t>(i), sample_at(walk, i), false}).calibration_completed) {
        return i;
      }
    }
    return walk.size();
  };
  EXPECT_EQ(completion_sample(258), completion_sample(0) + 258);
}

TEST(DevicePipeline, ReportsNotWalkingWhileStanding) {
  const formats::Recording demo = sim::GaitSimulator(sim::named_scenario("demo", 3)).simulate();
  DevicePipeline pipeline(DevicePipelineConfig{});
  pipeline.set_calibration(plausible_stats());
  std::size_t not_walking = 0;
  for (std::size_t i = 0; i < 600; ++i) {  // the first 3 s: standing
    not_walking +=
        pipeline.step({static_cast<std::uint32_t>(i), sample_at(demo, i), false}).readiness == Readiness::NotWalking
            ? 1U
            : 0U;
  }
  EXPECT_GE(not_walking, 600U - 130U);
}

TEST(DevicePipeline, ABridgedGapOfALinearSignalIsTheSignalItself) {
  // Linear interpolation restores a straight line exactly, so a bridged
  // pipeline must end where the unbroken one does.
  const auto ramp = [](std::uint32_t i) {
    const double x = 0.01 * i;
    return signal::SagittalSample{9.81 + 0.5 * x, -0.2 + 0.3 * x, 0.4 * x};
  };
  DevicePipelineConfig config;
  DevicePipeline gapped(config), unbroken(config);
  gapped.set_calibration(plausible_stats());
  unbroken.set_calibration(plausible_stats());
  for (std::uint32_t i = 0; i < 120; ++i) {
    unbroken.step({i, ramp(i), false});
    if (i < 100 || i > 103) {  // samples 100..103 never arrive
      gapped.step({i, ramp(i), false});
    }
  }
  const auto a = window_of(gapped);
  const auto b = window_of(unbroken);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k], b[k], 1e-5F) << k;
  }
  EXPECT_EQ(gapped.counters().bridged_samples, 4U);
}

TEST(DevicePipeline, ASampleBeyondTheSensorsRangeOrFloatIsAFaultLikeNaN) {
  const formats::Recording& walk = transitions_walk();
  DevicePipelineConfig config;
  DevicePipeline pipeline(config);
  pipeline.set_calibration(plausible_stats());
  std::uint32_t seq = 0;
  for (; seq < 700; ++seq) {
    (void)pipeline.step({seq, sample_at(walk, seq), false});
  }
  for (const signal::SagittalSample bad :
       {signal::SagittalSample{1e39, 0.0, 0.0}, signal::SagittalSample{9.81, 0.0, 40.0},
        signal::SagittalSample{9.81, -200.0, 0.0}}) {
    const DeviceStepResult r = pipeline.step({seq++, bad, false});
    EXPECT_EQ(r.readiness, Readiness::Fault);
    EXPECT_FALSE(r.window_ready);
  }
  EXPECT_EQ(pipeline.counters().invalid_samples, 3U);
  const DeviceStepResult next = pipeline.step({seq, sample_at(walk, seq), false});
  EXPECT_EQ(next.readiness, Readiness::InputGap) << "the window restarts, as after NaN";
  const signal::SagittalSample at_full_scale{config.input_limits.acc_limit_mps2, 0.0,
                                             -config.input_limits.gyro_limit_radps};
  EXPECT_NE(pipeline.step({seq + 1, at_full_scale, false}).readiness, Readiness::Fault) << "full scale is a value";
}

TEST(SampleRateMonitor, ValidOnlyWithinTwoPercentOfTheModelsRate) {
  const auto fraction_ok = [](double rate_hz, double seconds) {
    SampleRateMonitor monitor(200.0);
    std::size_t ok = 0, n = 0;
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(rate_hz * seconds); ++i) {
      const auto t_us = static_cast<std::uint64_t>(std::llround(1e9 + i * 1e6 / rate_hz));
      ok += monitor.add(i, t_us) ? 1U : 0U;
      ++n;
    }
    return static_cast<double>(ok) / static_cast<double>(n);
  };
  EXPECT_GT(fraction_ok(200.0, 5.0), 0.89) << "valid once half a second is measured";
  EXPECT_GT(fraction_ok(198.0, 5.0), 0.89);
  EXPECT_GT(fraction_ok(202.0, 5.0), 0.89);
  EXPECT_EQ(fraction_ok(190.0, 5.0), 0.0);
  EXPECT_EQ(fraction_ok(400.0, 5.0), 0.0);
  EXPECT_EQ(fraction_ok(100.0, 5.0), 0.0);
}

TEST(SampleRateMonitor, GapsDoNotBiasItAndAnMcuResetStartsAfresh) {
  SampleRateMonitor monitor(200.0);
  std::uint32_t seq = 4'294'967'000U;  // wraps during the test
  std::uint64_t t_us = 5'000'000;
  for (int i = 0; i < 400; ++i, seq += (i % 50 == 0 ? 5U : 1U), t_us += (i % 50 == 0 ? 25'000U : 5'000U)) {
    (void)monitor.add(seq, t_us);
  }
  ASSERT_TRUE(monitor.rate_hz());
  EXPECT_NEAR(*monitor.rate_hz(), 200.0, 0.5) << "lost samples are counted by seq";
  EXPECT_FALSE(monitor.add(0, 1'000)) << "time went back: measured afresh";
  EXPECT_FALSE(monitor.rate_hz());
}

namespace {

std::vector<DeviceInput> inputs_of(const formats::Recording& walk, std::uint32_t from, std::uint32_t to) {
  std::vector<DeviceInput> inputs;
  for (std::uint32_t i = from; i < to; ++i) {
    inputs.push_back({i, sample_at(walk, i), false});
  }
  return inputs;
}

const formats::Recording& long_walk() {
  static const formats::Recording walk = sim::GaitSimulator(sim::named_scenario("demo", 5)).simulate();
  return walk;
}

float max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  float worst = 0.0F;
  for (std::size_t k = 0; k < a.size(); ++k) {
    worst = std::max(worst, std::abs(a[k] - b[k]));
  }
  return worst;
}

// A pipeline that stepped through every sample, and one that started at
// `restart` (a restarted service) and then got the bridge's history.
struct WarmStartCase {
  DevicePipeline never_stopped;
  DevicePipeline restarted;
  std::size_t replayed = 0;

  WarmStartCase(const formats::Recording& walk, std::uint32_t restart, std::uint32_t history_samples)
      : never_stopped(DevicePipelineConfig{}), restarted(DevicePipelineConfig{}) {
    never_stopped.set_calibration(plausible_stats());
    restarted.set_calibration(plausible_stats());
    for (std::uint32_t i = 0; i < restart + 3; ++i) {
      never_stopped.step({i, sample_at(walk, i), false});
    }
    for (std::uint32_t i = restart; i < restart + 3; ++i) {
      EXPECT_EQ(restarted.step({i, sample_at(walk, i), false}).readiness, Readiness::InputGap);
    }
    // The bridge answers a little later: its history reaches past what the pipeline holds.
    const std::vector<DeviceInput> history = inputs_of(walk, restart + 1 - history_samples, restart + 2);
    replayed = restarted.warm_start(history);
  }
};

}  // namespace

TEST(DevicePipeline, WarmStartedFromTheSettlingTimeOfHistoryItIsThePipelineThatNeverStopped) {
  const formats::Recording& walk = long_walk();
  ASSERT_GT(walk.size(), 9400U);
  // 15 s of history: the pseudo-integrators' (τ = 1 s) start from rest has
  // decayed by e^-15 ≈ 3e-7, below float resolution of the window.
  WarmStartCase c(walk, 9000, 3000);
  EXPECT_EQ(c.replayed, 3000U + 2U) << "the history before the held samples, then the three held ones";
  EXPECT_FALSE(c.restarted.settling());
  for (std::uint32_t i = 9003; i < 9400; ++i) {
    const DeviceStepResult expected = c.never_stopped.step({i, sample_at(walk, i), false});
    const DeviceStepResult got = c.restarted.step({i, sample_at(walk, i), false});
    ASSERT_EQ(got.readiness, expected.readiness) << i;
    ASSERT_LE(max_difference(window_of(c.restarted), window_of(c.never_stopped)), 1e-6F) << i;
  }
}

TEST(DevicePipeline, WarmStartedFromThreeSecondsItIsValidAtOnceAndFromLessItSettlesTheRestLive) {
  const formats::Recording& walk = long_walk();
  WarmStartCase full(walk, 9000, 600);
  EXPECT_EQ(full.restarted.step({9003, sample_at(walk, 9003), false}).readiness, Readiness::Valid);
  // As good as after 3 s of continuous walking: a 5 % residue of the integrators at most.
  full.never_stopped.step({9003, sample_at(walk, 9003), false});
  EXPECT_LT(max_difference(window_of(full.restarted), window_of(full.never_stopped)), 0.5F);

  WarmStartCase part(walk, 9000, 300);
  EXPECT_EQ(part.replayed, 302U);
  EXPECT_TRUE(part.restarted.settling());
  std::uint32_t first_valid = 0;
  for (std::uint32_t i = 9003; i < 9600 && first_valid == 0; ++i) {
    if (part.restarted.step({i, sample_at(walk, i), false}).readiness == Readiness::Valid) {
      first_valid = i;
    }
  }
  // 600 samples counted from the first one of the history (seq 8701).
  EXPECT_EQ(first_valid, 8701U + 599U);
}

TEST(DevicePipeline, AWarmStartThatWouldLeaveAHoleOrIsNotNeededChangesNothing) {
  const formats::Recording& walk = long_walk();
  DevicePipeline restarted{DevicePipelineConfig{}};
  restarted.set_calibration(plausible_stats());
  EXPECT_EQ(restarted.warm_start(inputs_of(walk, 0, 600)), 0U) << "nothing held yet";
  for (std::uint32_t i = 9000; i < 9003; ++i) {
    restarted.step({i, sample_at(walk, i), false});
  }
  EXPECT_EQ(restarted.warm_start(inputs_of(walk, 8000, 8990)), 0U) << "ends 10 samples before the held ones";
  EXPECT_EQ(restarted.warm_start({}), 0U);
  EXPECT_TRUE(restarted.settling());
  EXPECT_EQ(restarted.warm_start(inputs_of(walk, 8400, 9000)), 603U);
  EXPECT_FALSE(restarted.settling());
  EXPECT_EQ(restarted.warm_start(inputs_of(walk, 8400, 9000)), 0U) << "settled: not needed";
  EXPECT_EQ(restarted.counters().samples, 3U) << "replayed samples are not counted again";
}

TEST(DevicePipeline, AfterACutLinkTheBridgesHistoryFillsTheGapItsOwnSamplesSpan) {
  const formats::Recording& walk = long_walk();
  DevicePipeline pipeline{DevicePipelineConfig{}};
  pipeline.set_calibration(plausible_stats());
  for (std::uint32_t i = 8000; i < 9000; ++i) {
    pipeline.step({i, sample_at(walk, i), false});
  }
  // 2 s lost between bridge and estimator; the bridge kept receiving them.
  for (std::uint32_t i = 9400; i < 9420; ++i) {
    ASSERT_EQ(pipeline.step({i, sample_at(walk, i), false}).readiness, Readiness::InputGap);
  }
  ASSERT_TRUE(pipeline.settling());
  EXPECT_EQ(pipeline.warm_start(inputs_of(walk, 9420 - 800, 9421)), 800U) << "up to the newest sample it has";
  EXPECT_FALSE(pipeline.settling());
  EXPECT_EQ(pipeline.step({9419, sample_at(walk, 9419), false}).readiness, Readiness::Fault) << "had it already";
  EXPECT_EQ(pipeline.step({9420, sample_at(walk, 9420), false}).readiness, Readiness::Valid);
}

// Rest is the filters' right start only if the device was at rest from the
// start: a start in motion followed by a pause long enough to count as
// standing (a slow walker's stance) leaves it settling; a start at rest
// settles at the standstill.
TEST(DevicePipeline, OnlyAStandstillSinceTheStartSettlesAtOnce) {
  const auto settling_after = [](double first_gyro_radps) {
    DevicePipeline pipeline{DevicePipelineConfig{}};
    pipeline.set_calibration(plausible_stats());
    std::uint32_t seq = 0;
    pipeline.step({seq++, {9.81, 0.0, first_gyro_radps}, false});
    for (int i = 0; i < 100; ++i) {  // 0.5 s quiet: standing
      pipeline.step({seq++, {9.81, 0.0, 0.0}, false});
    }
    return pipeline.settling();
  };
  EXPECT_FALSE(settling_after(0.0)) << "at rest since the start";
  EXPECT_TRUE(settling_after(3.0)) << "moving at the start, then a pause";
}

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "gaitdds/core/signal/preprocessor.hpp"
#include "golden_csv.hpp"

using namespace gaitdds::core;

namespace {

signal::NormalizationStats unit_stats() {
  signal::NormalizationStats stats;
  stats.mean = {9.81, 0.0, 0.0, 9.81, 0.0, 0.0};
  stats.std = {3.0, 2.0, 2.5, 0.5, 0.4, 0.3};
  return stats;
}

std::vector<signal::SagittalSample> random_walk_signal(std::size_t count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> acc_noise(0.0, 3.0);
  std::normal_distribution<double> gyro_noise(0.0, 2.0);
  std::vector<signal::SagittalSample> samples(count);
  for (auto& s : samples) {
    s = {9.81 + acc_noise(rng), acc_noise(rng), gyro_noise(rng)};
  }
  return samples;
}

std::vector<float> streaming_window(const signal::Preprocessor& p) {
  std::vector<float> window(p.window().flattened_size());
  p.window().copy_flattened(window);
  return window;
}

}  // namespace

TEST(FeatureExtractor, MatchesScipyPipelineFromSteadyStateStart) {
  const gaitdds::test::GoldenCsv golden("pipeline_features.csv");
  const auto acc_long = golden.column("acc_long_mps2");
  const auto acc_ap = golden.column("acc_ap_mps2");
  const auto gyro_ml = golden.column("gyro_ml_radps");
  std::vector<signal::SagittalSample> samples;
  for (std::size_t n = 0; n < golden.rows(); ++n) {
    samples.push_back({acc_long[n], acc_ap[n], gyro_ml[n]});
  }
  const auto features = signal::extract_features(signal::FeatureConfig{}, samples);
  ASSERT_EQ(features.size(), samples.size());
  for (std::size_t f = 0; f < signal::kFeatureCount; ++f) {
    const auto expected = golden.column(std::string(signal::kFeatureNames[f]));
    SCOPED_TRACE(std::string(signal::kFeatureNames[f]));
    for (std::size_t n = 0; n < samples.size(); ++n) {
      ASSERT_TRUE(features[n].has_value());
      ASSERT_NEAR((*features[n])[f], expected[n], 1e-9 * std::max(1.0, std::abs(expected[n]))) << "n=" << n;
    }
  }
}

TEST(Preprocessor, StreamingAndBatchAreBitIdenticalOnALongRandomSignal) {
  auto samples = random_walk_signal(120'000, 7);
  // Sprinkle invalid samples so that window restarts are covered too.
  for (std::size_t n : {500U, 501U, 40'000U, 99'999U}) {
    samples[n].gyro_ml_radps = std::numeric_limits<double>::quiet_NaN();
  }
  const signal::FeatureConfig config;
  const signal::WindowBatch batch = signal::build_windows(config, unit_stats(), samples);

  signal::Preprocessor streaming(config, unit_stats());
  std::size_t row = 0;
  for (std::size_t n = 0; n < samples.size(); ++n) {
    const signal::PreprocessStatus status = streaming.step(samples[n]);
    ASSERT_EQ(status, batch.status[n]) << "n=" << n;
    if (status != signal::PreprocessStatus::WindowReady) {
      continue;
    }
    ASSERT_LT(row, batch.rows());
    ASSERT_EQ(batch.sample_indices[row], n);
    const auto window = streaming_window(streaming);
    const auto batch_row = batch.row(row);
    ASSERT_EQ(std::memcmp(window.data(), batch_row.data(), window.size() * sizeof(float)), 0) << "n=" << n;
    ++row;
  }
  EXPECT_EQ(row, batch.rows());
  // 4 invalid samples in 3 runs; each run costs the invalid samples plus 59 filling ones.
  EXPECT_EQ(batch.rows(), samples.size() - 59 - 3 * 59 - 4);
}

TEST(Preprocessor, WindowIsReadyAfterExactlyWindowLengthSamples) {
  signal::Preprocessor p(signal::FeatureConfig{}, unit_stats());
  const auto samples = random_walk_signal(61, 1);
  for (std::size_t n = 0; n < 59; ++n) {
    EXPECT_EQ(p.step(samples[n]), signal::PreprocessStatus::WindowFilling) << n;
  }
  EXPECT_EQ(p.step(samples[59]), signal::PreprocessStatus::WindowReady);
  EXPECT_EQ(p.step(samples[60]), signal::PreprocessStatus::WindowReady);
}

TEST(Preprocessor, NonFiniteInputIsFlaggedAndNeverReachesTheWindow) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    signal::Preprocessor p(signal::FeatureConfig{}, unit_stats());
    const auto samples = random_walk_signal(200, 3);
    for (std::size_t n = 0; n < 100; ++n) {
      (void)p.step(samples[n]);
    }
    const auto before = streaming_window(p);
    EXPECT_EQ(p.step({bad, 0.0, 0.0}), signal::PreprocessStatus::InvalidInput);
    EXPECT_EQ(p.step({0.0, bad, 0.0}), signal::PreprocessStatus::InvalidInput);
    EXPECT_EQ(p.step({0.0, 0.0, bad}), signal::PreprocessStatus::InvalidInput);
    EXPECT_EQ(p.invalid_samples(), 3U);
    EXPECT_FALSE(p.last_features().has_value());
    EXPECT_EQ(streaming_window(p), before) << "an invalid sample must not enter the window";
    EXPECT_FALSE(p.window().ready());

    // The filters continue from their state before the invalid samples: the
    // next valid sample gives the same features as if the bad ones never came.
    signal::Preprocessor reference(signal::FeatureConfig{}, unit_stats());
    for (std::size_t n = 0; n < 101; ++n) {
      (void)reference.step(samples[n]);
    }
    (void)p.step(samples[100]);
    EXPECT_EQ(p.last_features(), reference.last_features());
    for (std::size_t n = 101; n < 159; ++n) {
      EXPECT_EQ(p.step(samples[n]), signal::PreprocessStatus::WindowFilling);
    }
    EXPECT_EQ(p.step(samples[159]), signal::PreprocessStatus::WindowReady);
    for (const float v : streaming_window(p)) {
      ASSERT_TRUE(std::isfinite(v));
    }
  }
}

TEST(Preprocessor, WithoutNormalizationItReportsUncalibratedButComputesFeatures) {
  signal::Preprocessor p{signal::FeatureConfig{}};
  EXPECT_FALSE(p.calibrated());
  EXPECT_EQ(p.step({9.81, 0.0, 0.0}), signal::PreprocessStatus::Uncalibrated);
  ASSERT_TRUE(p.last_features().has_value());
  EXPECT_NEAR((*p.last_features())[0], 9.81, 1e-12);
  p.set_normalization(unit_stats());
  EXPECT_TRUE(p.calibrated());
  EXPECT_EQ(p.step({9.81, 0.0, 0.0}), signal::PreprocessStatus::WindowFilling);
}

TEST(Preprocessor, ResetRestartsFiltersAndWindow) {
  const auto samples = random_walk_signal(200, 5);
  signal::Preprocessor p(signal::FeatureConfig{}, unit_stats());
  for (std::size_t n = 0; n < 100; ++n) {
    (void)p.step(samples[n]);
  }
  p.reset();
  signal::Preprocessor fresh(signal::FeatureConfig{}, unit_stats());
  for (std::size_t n = 100; n < 200; ++n) {
    ASSERT_EQ(p.step(samples[n]), fresh.step(samples[n]));
  }
  EXPECT_EQ(streaming_window(p), streaming_window(fresh));
}

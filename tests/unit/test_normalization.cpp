#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gaitdds/core/signal/normalization.hpp"

using namespace gaitdds::core;

namespace {
std::vector<signal::FeatureVector> random_features(std::size_t count) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<signal::FeatureVector> rows(count);
  for (auto& row : rows) {
    for (std::size_t f = 0; f < signal::kFeatureCount; ++f) {
      row[f] = 100.0 * static_cast<double>(f) + (1.0 + static_cast<double>(f)) * noise(rng);
    }
  }
  return rows;
}
}  // namespace

TEST(NormalizationAccumulator, MatchesTwoPassPopulationStatistics) {
  const auto rows = random_features(5000);
  signal::NormalizationAccumulator accumulator;
  for (const auto& row : rows) {
    accumulator.add(row);
  }
  const signal::NormalizationStats stats = accumulator.finish(1);
  EXPECT_EQ(stats.samples_used, rows.size());
  for (std::size_t f = 0; f < signal::kFeatureCount; ++f) {
    double mean = 0.0;
    for (const auto& row : rows) {
      mean += row[f];
    }
    mean /= static_cast<double>(rows.size());
    double variance = 0.0;
    for (const auto& row : rows) {
      variance += (row[f] - mean) * (row[f] - mean);
    }
    variance /= static_cast<double>(rows.size());
    EXPECT_NEAR(stats.mean[f], mean, 1e-9);
    EXPECT_NEAR(stats.std[f], std::sqrt(variance), 1e-9);
  }
}

TEST(NormalizationAccumulator, SkipsAndCountsNonFiniteVectors) {
  signal::NormalizationAccumulator accumulator;
  for (const auto& row : random_features(100)) {
    accumulator.add(row);
  }
  signal::FeatureVector bad = random_features(1)[0];
  bad[4] = std::numeric_limits<double>::quiet_NaN();
  accumulator.add(bad);
  bad[4] = std::numeric_limits<double>::infinity();
  accumulator.add(bad);
  EXPECT_EQ(accumulator.count(), 100U);
  EXPECT_EQ(accumulator.skipped(), 2U);
  EXPECT_TRUE(std::isfinite(accumulator.finish(100).std[4]));
}

TEST(NormalizationAccumulator, ConstantChannelIsAnErrorNamingTheFeature) {
  signal::NormalizationAccumulator accumulator;
  for (auto row : random_features(100)) {
    row[2] = 0.25;  // a dead gyroscope
    accumulator.add(row);
  }
  try {
    (void)accumulator.finish(10);
    FAIL() << "expected NormalizationError";
  } catch (const signal::NormalizationError& e) {
    EXPECT_NE(std::string(e.what()).find("gyro_ml_lp"), std::string::npos) << e.what();
  }
}

TEST(NormalizationAccumulator, TooFewSamplesIsAnError) {
  signal::NormalizationAccumulator accumulator;
  EXPECT_THROW((void)accumulator.finish(0), signal::NormalizationError);
  for (const auto& row : random_features(10)) {
    accumulator.add(row);
  }
  EXPECT_THROW((void)accumulator.finish(11), signal::NormalizationError);
  EXPECT_NO_THROW((void)accumulator.finish(10));
}

TEST(Normalizer, AppliesZScore) {
  signal::NormalizationStats stats;
  stats.mean = {1, 2, 3, 4, 5, 6};
  stats.std = {2, 2, 2, 4, 4, 4};
  const signal::Normalizer normalizer(stats);
  signal::FeatureVector out{};
  ASSERT_TRUE(normalizer.apply({3, 2, 1, 8, 5, 2}, out));
  const signal::FeatureVector expected{1, 0, -1, 1, 0, -1};
  EXPECT_EQ(out, expected);
}

TEST(Normalizer, RejectsZeroNegativeOrNonFiniteStatistics) {
  for (const double bad_std : {0.0, -1.0, signal::kMinFeatureStd, std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity()}) {
    signal::NormalizationStats stats;
    stats.mean = {0, 0, 0, 0, 0, 0};
    stats.std = {1, 1, 1, 1, 1, 1};
    stats.std[3] = bad_std;
    EXPECT_THROW(signal::Normalizer{stats}, signal::NormalizationError) << bad_std;
  }
  signal::NormalizationStats stats;
  stats.std = {1, 1, 1, 1, 1, 1};
  stats.mean[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(signal::Normalizer{stats}, signal::NormalizationError);
}

TEST(Normalizer, FlagsNonFiniteInputInsteadOfPropagatingIt) {
  signal::NormalizationStats stats;
  stats.std = {1, 1, 1, 1, 1, 1};
  const signal::Normalizer normalizer(stats);
  signal::FeatureVector out{};
  EXPECT_FALSE(normalizer.apply({0, 0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}, out));
  EXPECT_FALSE(normalizer.apply({0, 0, 0, 0, 0, std::numeric_limits<double>::infinity()}, out));
}

TEST(Normalizer, FlagsAFiniteInputWhoseZScoreOverflows) {
  signal::NormalizationStats stats;
  stats.std = {1e-3, 1, 1, 1, 1, 1};
  const signal::Normalizer normalizer(stats);
  signal::FeatureVector out{};
  EXPECT_FALSE(normalizer.apply({std::numeric_limits<double>::max(), 0, 0, 0, 0, 0}, out));
}

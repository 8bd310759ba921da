#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "gaitdds/core/signal/feature_window.hpp"

using namespace gaitdds::core;

namespace {
signal::FeatureVector sample_numbered(int k) {
  signal::FeatureVector v{};
  for (std::size_t f = 0; f < signal::kFeatureCount; ++f) {
    v[f] = 10.0 * k + static_cast<double>(f);
  }
  return v;
}
}  // namespace

TEST(FeatureWindow, FlattensOldestFirstAcrossTheRingWrap) {
  signal::FeatureWindow window(4);
  for (int k = 1; k <= 7; ++k) {  // wraps the 4-row ring
    window.push(sample_numbered(k));
  }
  std::vector<float> flat(window.flattened_size());
  window.copy_flattened(flat);
  ASSERT_EQ(flat.size(), 24U);
  // Holds samples 4, 5, 6, 7, oldest first, features in order.
  for (std::size_t row = 0; row < 4; ++row) {
    for (std::size_t f = 0; f < signal::kFeatureCount; ++f) {
      EXPECT_EQ(flat[row * signal::kFeatureCount + f],
                static_cast<float>(10.0 * (4.0 + static_cast<double>(row)) + static_cast<double>(f)));
    }
  }
}

TEST(FeatureWindow, PaperWindowHas360Inputs) {
  signal::FeatureWindow window(signal::FeatureConfig{}.window_length_samples);
  EXPECT_EQ(window.flattened_size(), 360U);
  EXPECT_EQ(signal::FeatureConfig{}.network_input_size(), 360U);
}

TEST(FeatureWindow, ReadyOnlyAfterLengthPushesSinceLastInvalidate) {
  signal::FeatureWindow window(3);
  EXPECT_FALSE(window.ready());
  window.push(sample_numbered(1));
  window.push(sample_numbered(2));
  EXPECT_FALSE(window.ready());
  window.push(sample_numbered(3));
  EXPECT_TRUE(window.ready());
  window.invalidate();
  EXPECT_FALSE(window.ready());
  window.push(sample_numbered(4));
  window.push(sample_numbered(5));
  EXPECT_FALSE(window.ready());
  window.push(sample_numbered(6));
  EXPECT_TRUE(window.ready());
}

TEST(FeatureWindow, NoTimeHistoryBaselineIsOneSample) {
  signal::FeatureWindow window(1);
  window.push(sample_numbered(1));
  window.push(sample_numbered(2));
  std::vector<float> flat(6);
  window.copy_flattened(flat);
  EXPECT_EQ(flat[0], 20.0F);
  EXPECT_EQ(flat[5], 25.0F);
}

TEST(FeatureWindow, RejectsWrongOutputSizeAndZeroLength) {
  signal::FeatureWindow window(2);
  std::vector<float> wrong(11);
  EXPECT_THROW(window.copy_flattened(wrong), std::invalid_argument);
  EXPECT_THROW(signal::FeatureWindow{0}, std::invalid_argument);
}

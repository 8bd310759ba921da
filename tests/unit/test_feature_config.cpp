#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "gaitdds/core/signal/feature_config.hpp"

using namespace gaitdds::core;

TEST(FeatureConfigValidate, NamesTheBadField) {
  const auto message_for = [](signal::FeatureConfig config) {
    try {
      config.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  signal::FeatureConfig c;
  EXPECT_EQ(message_for(c), "accepted");
  c.sample_rate_hz = 0.0;
  EXPECT_NE(message_for(c).find("sample_rate_hz"), std::string::npos);
  c = {};
  c.lowpass_cutoff_hz = 150.0;
  EXPECT_NE(message_for(c).find("lowpass_cutoff_hz"), std::string::npos);
  c = {};
  c.window_length_samples = 0;
  EXPECT_NE(message_for(c).find("window_length_samples"), std::string::npos);
  c = {};
  c.angle_time_constant_s = -1.0;
  EXPECT_NE(message_for(c).find("angle_time_constant_s"), std::string::npos);
}

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "gaitdds/core/signal/mounting.hpp"

using namespace gaitdds::core;

TEST(SignedAxis, ParsesAllSixAxes) {
  EXPECT_EQ(signal::SignedAxis::parse("x"), (signal::SignedAxis{0, 1}));
  EXPECT_EQ(signal::SignedAxis::parse("+y"), (signal::SignedAxis{1, 1}));
  EXPECT_EQ(signal::SignedAxis::parse("-z"), (signal::SignedAxis{2, -1}));
  EXPECT_EQ((signal::SignedAxis{2, -1}).to_string(), "-z");
}

TEST(SignedAxis, RejectsAnythingElseQuotingIt) {
  for (const char* bad : {"", "+", "w", "xx", "--x", "X", " x"}) {
    try {
      (void)signal::SignedAxis::parse(bad);
      FAIL() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(MountingConfig, DefaultIsIdentity) {
  const signal::MountingConfig mounting;
  EXPECT_EQ(mounting.to_shank_frame(signal::Vec3{1, 2, 3}), (signal::Vec3{1, 2, 3}));
  const signal::SagittalSample s = mounting.to_sagittal({0.5, 9.81, 0.1}, {0.2, 0.3, 4.0});
  EXPECT_EQ(s.acc_long_mps2, 9.81);
  EXPECT_EQ(s.acc_ap_mps2, 0.5);
  EXPECT_EQ(s.gyro_ml_radps, 4.0);
  EXPECT_EQ(mounting.describe(), "anterior=+x proximal=+y right=+z");
}

// A right-shank sensor mounted laterally with x anterior, y proximal, z lateral
// (= right), and the same part mounted laterally on the left shank: turned by
// 180° about the long axis, so its x points posterior and z to the left.
// Both must give one sagittal convention for the same motion.
TEST(MountingConfig, LeftAndRightLegsMapOntoOneConvention) {
  const signal::MountingConfig right_leg = signal::MountingConfig::from_text("+x", "+y", "+z");
  const signal::MountingConfig left_leg = signal::MountingConfig::from_text("-x", "+y", "-z");
  // Mid-swing: shank rotating forward at 4 rad/s, specific force 9 m/s² up and 2 m/s² forward.
  const signal::SagittalSample from_right = right_leg.to_sagittal({2.0, 9.0, 0.3}, {0.1, 0.2, 4.0});
  const signal::SagittalSample from_left = left_leg.to_sagittal({-2.0, 9.0, -0.3}, {-0.1, 0.2, -4.0});
  EXPECT_EQ(from_right.acc_long_mps2, from_left.acc_long_mps2);
  EXPECT_EQ(from_right.acc_ap_mps2, from_left.acc_ap_mps2);
  EXPECT_EQ(from_right.gyro_ml_radps, from_left.gyro_ml_radps);
  EXPECT_GT(from_left.gyro_ml_radps, 0.0) << "forward swing is positive";
}

TEST(MountingConfig, HangingSensorWithXDownReadsGravityUp) {
  // e.g. HuGaDB shanks: acc_x ≈ -1 g standing, so sensor x points distal.
  const signal::MountingConfig mounting = signal::MountingConfig::from_text("+z", "-x", "-y");
  const signal::SagittalSample standing = mounting.to_sagittal({-9.81, 0.0, 0.0}, {0, 0, 0});
  EXPECT_EQ(standing.acc_long_mps2, 9.81);
}

TEST(MountingConfig, RejectsARepeatedAxis) {
  EXPECT_THROW((void)signal::MountingConfig::from_text("+x", "-x", "+z"), std::invalid_argument);
  EXPECT_THROW((void)signal::MountingConfig::from_text("+y", "+y", "+z"), std::invalid_argument);
}

TEST(MountingConfig, RejectsAMirrorImage) {
  // Flipping one axis of a valid mapping makes it left-handed.
  try {
    (void)signal::MountingConfig::from_text("+x", "+y", "-z");
    FAIL() << "accepted a left-handed mapping";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mirror"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)signal::MountingConfig::from_text("+y", "+x", "+z"), std::invalid_argument);
  EXPECT_NO_THROW((void)signal::MountingConfig::from_text("+y", "+x", "-z"));
}

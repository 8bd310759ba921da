#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "gaitdds/core/online/estimate_checks.hpp"

namespace {

using namespace gaitdds::core::online;

PhaseEstimateValues phase_at(double percent, double norm = 1.0, double slope_deg = 0.0) {
  const double angle = 2.0 * std::numbers::pi * percent / 100.0;
  return {percent, norm * std::cos(angle), norm * std::sin(angle), slope_deg};
}

TEST(EstimateChecks, APlausiblePhaseAndModePass) {
  const EstimateBounds bounds;
  EXPECT_EQ(check_phase_estimate(phase_at(0.0), bounds), 0);
  EXPECT_EQ(check_phase_estimate(phase_at(99.99, 0.8, -35.0), bounds), 0);
  EXPECT_EQ(check_mode_estimate({2, {0.05, 0.05, 0.9}}, bounds), 0);
}

TEST(EstimateChecks, EachRuleHasItsOwnBit) {
  const EstimateBounds bounds;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_phase_estimate({inf, 1.0, 0.0, 0.0}, bounds), estimate_check::kNotFinite);
  EXPECT_EQ(check_phase_estimate({100.0, 1.0, 0.0, 0.0}, bounds), estimate_check::kPhaseOutOfRange);
  EXPECT_EQ(check_phase_estimate({-0.5, 1.0, 0.0, 0.0}, bounds), estimate_check::kPhaseOutOfRange);
  EXPECT_EQ(check_phase_estimate({0.0, 0.0, 0.0, 0.0}, bounds), estimate_check::kLowConfidence)
      << "a (0, 0) phase vector has no angle: the network does not know";
  EXPECT_EQ(check_phase_estimate(phase_at(20.0, 2.0), bounds), estimate_check::kLowConfidence);
  EXPECT_EQ(check_phase_estimate(phase_at(20.0, 1.0, 51.0), bounds), estimate_check::kSlopeOutOfRange);
  EXPECT_EQ(check_mode_estimate({-1, {0.9, 0.05, 0.05}}, bounds), estimate_check::kModeOutOfRange);
  EXPECT_EQ(check_mode_estimate({0, {1.2, -0.1, -0.1}}, bounds), estimate_check::kModeOutOfRange);
  EXPECT_EQ(check_mode_estimate({0, {0.9, 0.05, 0.06}}, bounds), estimate_check::kModeOutOfRange) << "sum 1.01";
  EXPECT_EQ(check_mode_estimate({0, {0.45, 0.35, 0.2}}, bounds), estimate_check::kLowConfidence);
  EXPECT_EQ(describe_failed_checks(estimate_check::kNotFinite | estimate_check::kLowConfidence),
            "not finite, low confidence");
}

TEST(EstimateChecks, BoundsThatAreNotSaneAreRefusedByName) {
  EstimateBounds bounds;
  bounds.min_top_probability = 0.3;
  EXPECT_THROW(bounds.validate(), std::invalid_argument);
  bounds = {};
  bounds.slope_limit_deg = 90.0;
  try {
    bounds.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "slope_limit_deg: must be in (0, 60]");
  }
  bounds = {};
  bounds.level_walking_max_slope_deg = 0.0;
  EXPECT_THROW(bounds.validate(), std::invalid_argument);
  EXPECT_NO_THROW(EstimateBounds{}.validate());
}

TEST(EstimateChecks, ASlopeAgainstTheModeIsADisagreementOfItsKind) {
  const EstimateBounds bounds;  // 5° against the stairs' direction, 10° on level ground
  constexpr int kLevel = 0, kAscent = 1, kDescent = 2;
  EXPECT_EQ(mode_slope_disagreement(kAscent, 25.0, bounds), ModeSlopeDisagreement::kNone);
  EXPECT_EQ(mode_slope_disagreement(kAscent, -5.0, bounds), ModeSlopeDisagreement::kNone);
  EXPECT_EQ(mode_slope_disagreement(kAscent, -5.1, bounds), ModeSlopeDisagreement::kAscentWithDownSlope);
  EXPECT_EQ(mode_slope_disagreement(kDescent, 5.1, bounds), ModeSlopeDisagreement::kDescentWithUpSlope);
  EXPECT_EQ(mode_slope_disagreement(kDescent, -30.0, bounds), ModeSlopeDisagreement::kNone);
  EXPECT_EQ(mode_slope_disagreement(kLevel, 10.0, bounds), ModeSlopeDisagreement::kNone);
  EXPECT_EQ(mode_slope_disagreement(kLevel, -10.1, bounds), ModeSlopeDisagreement::kLevelWithSlope);
  EXPECT_EQ(describe_failed_checks(estimate_check::kModeSlopeDisagree), "mode and slope disagree");
}

}  // namespace

#include <gtest/gtest.h>

#include <cmath>

#include "gaitdds/core/signal/gait_phase.hpp"

using namespace gaitdds::core;

TEST(GaitPhase, RoundTripOverTheWholeStride) {
  for (int i = 0; i < 10000; ++i) {
    const double phase = i * 0.01;
    const double back = signal::vector_to_phase(signal::phase_to_vector(phase));
    ASSERT_LT(signal::circular_phase_error(back, phase), 1e-9) << phase;
    ASSERT_GE(back, 0.0);
    ASSERT_LT(back, 100.0);
  }
}

TEST(GaitPhase, VectorIsOnTheUnitCircleAtTheCardinalPoints) {
  EXPECT_NEAR(signal::phase_to_vector(0.0).x, 1.0, 1e-15);
  EXPECT_NEAR(signal::phase_to_vector(25.0).y, 1.0, 1e-15);
  EXPECT_NEAR(signal::phase_to_vector(50.0).x, -1.0, 1e-15);
  EXPECT_NEAR(signal::phase_to_vector(75.0).y, -1.0, 1e-15);
}

TEST(GaitPhase, HundredPercentWrapsToZero) {
  EXPECT_LT(signal::vector_to_phase(signal::phase_to_vector(100.0)), 1e-9);
  EXPECT_EQ(signal::wrap_phase_percent(100.0), 0.0);
  EXPECT_NEAR(signal::wrap_phase_percent(-1.0), 99.0, 1e-12);
  EXPECT_NEAR(signal::wrap_phase_percent(263.0), 63.0, 1e-12);
  EXPECT_EQ(signal::wrap_phase_percent(-1e-18), 0.0);
  // Just below 0 in the back transform (y slightly negative) lands just below 100.
  const double just_before_touchdown = signal::vector_to_phase({1.0, -1e-6});
  EXPECT_GT(just_before_touchdown, 99.99);
  EXPECT_LT(just_before_touchdown, 100.0);
}

TEST(GaitPhase, BackTransformIgnoresTheRadius) {
  const signal::PhaseVector v = signal::phase_to_vector(40.0);
  EXPECT_NEAR(signal::vector_to_phase({0.3 * v.x, 0.3 * v.y}), 40.0, 1e-9);
  EXPECT_EQ(signal::vector_to_phase({0.0, 0.0}), 0.0);
}

TEST(GaitPhase, CircularErrorWrapsAtHundredPercent) {
  EXPECT_NEAR(signal::circular_phase_error(99.0, 1.0), 2.0, 1e-12);
  EXPECT_NEAR(signal::circular_phase_error(1.0, 99.0), 2.0, 1e-12);
  EXPECT_NEAR(signal::circular_phase_error(10.0, 60.0), 50.0, 1e-12);
  EXPECT_NEAR(signal::circular_phase_error(63.0, 60.5), 2.5, 1e-12);
  EXPECT_EQ(signal::circular_phase_error(42.0, 42.0), 0.0);
}

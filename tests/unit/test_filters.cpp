#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitdds/core/signal/feature_config.hpp"
#include "gaitdds/core/signal/iir_filter.hpp"
#include "golden_csv.hpp"

using namespace gaitdds::core;

namespace {

const signal::FeatureConfig kPaper{};

signal::FilterCoefficients filter_named(const std::string& name) {
  if (name == "butterworth") {
    return signal::design_butterworth_lowpass_2nd_order(kPaper.lowpass_cutoff_hz, kPaper.sample_rate_hz);
  }
  if (name == "pseudo_angle") {
    return signal::design_pseudo_integrator(kPaper.angle_time_constant_s, kPaper.sample_rate_hz);
  }
  return signal::design_pseudo_integrator(kPaper.velocity_time_constant_s, kPaper.sample_rate_hz);
}

void expect_coefficients_near(const signal::FilterCoefficients& c, const std::array<double, 3>& b,
                              const std::array<double, 3>& a, double tolerance) {
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.b[i], b[i], tolerance) << "b" << i;
    EXPECT_NEAR(c.a[i], a[i], tolerance) << "a" << i;
  }
}

}  // namespace

TEST(FilterDesign, ButterworthMatchesDesignDocument) {
  expect_coefficients_near(filter_named("butterworth"), {0.02785977, 0.05571953, 0.02785977},
                           {1.0, -1.47548044, 0.58691951}, 1e-7);
}

TEST(FilterDesign, PseudoIntegratorsMatchDesignDocument) {
  expect_coefficients_near(filter_named("pseudo_angle"), {0.00249377, 0.00249377, 0.0}, {1.0, -0.99501247, 0.0}, 1e-7);
  expect_coefficients_near(filter_named("pseudo_velocity"), {0.00744417, 0.00744417, 0.0}, {1.0, -0.98511166, 0.0},
                           1e-7);
}

TEST(FilterDesign, AllCoefficientsMatchScipy) {
  const gaitdds::test::GoldenCsv golden("filter_coefficients.csv");
  ASSERT_EQ(golden.rows(), 3U);
  for (std::size_t r = 0; r < golden.rows(); ++r) {
    const auto fields = golden.row_text(r);
    SCOPED_TRACE(fields[0]);
    expect_coefficients_near(filter_named(fields[0]),
                             {std::stod(fields[1]), std::stod(fields[2]), std::stod(fields[3])},
                             {std::stod(fields[4]), std::stod(fields[5]), std::stod(fields[6])}, 1e-15);
  }
}

TEST(FilterDesign, RejectsImpossibleParameters) {
  EXPECT_THROW((void)signal::design_butterworth_lowpass_2nd_order(100.0, 200.0), std::invalid_argument);
  EXPECT_THROW((void)signal::design_butterworth_lowpass_2nd_order(0.0, 200.0), std::invalid_argument);
  EXPECT_THROW((void)signal::design_butterworth_lowpass_2nd_order(12.0, std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)signal::design_pseudo_integrator(0.0, 200.0), std::invalid_argument);
  EXPECT_THROW((void)signal::design_pseudo_integrator(1.0, -200.0), std::invalid_argument);
}

TEST(IirFilter, ImpulseAndStepResponsesMatchScipy) {
  const gaitdds::test::GoldenCsv golden("filter_responses.csv");
  for (const std::string name : {"butterworth", "pseudo_angle", "pseudo_velocity"}) {
    SCOPED_TRACE(name);
    const auto impulse_expected = golden.column(name + "_impulse");
    const auto step_expected = golden.column(name + "_step");
    signal::IirFilter impulse_filter(filter_named(name));
    signal::IirFilter step_filter(filter_named(name));
    for (std::size_t n = 0; n < golden.rows(); ++n) {
      EXPECT_NEAR(impulse_filter.step(n == 0 ? 1.0 : 0.0), impulse_expected[n], 1e-15) << "n=" << n;
      EXPECT_NEAR(step_filter.step(1.0), step_expected[n], 1e-14) << "n=" << n;
    }
  }
}

TEST(IirFilter, ButterworthAttenuatesCutoffByThreeDecibels) {
  signal::IirFilter filter(filter_named("butterworth"));
  const double frequency_hz = kPaper.lowpass_cutoff_hz;
  const auto input = [&](std::size_t n) {
    return std::sin(2.0 * std::numbers::pi * frequency_hz * static_cast<double>(n) / kPaper.sample_rate_hz);
  };
  // Settle for 2 s, then compare RMS over 1000 samples = exactly 60 periods of 12 Hz.
  std::size_t n = 0;
  for (; n < 400; ++n) {
    (void)filter.step(input(n));
  }
  double input_energy = 0.0;
  double output_energy = 0.0;
  for (; n < 1400; ++n) {
    const double x = input(n);
    const double y = filter.step(x);
    input_energy += x * x;
    output_energy += y * y;
  }
  const double attenuation_db = -10.0 * std::log10(output_energy / input_energy);
  EXPECT_NEAR(attenuation_db, 3.01, 0.05);
}

TEST(IirFilter, SteadyStateStartHasNoTransient) {
  for (const std::string name : {"butterworth", "pseudo_angle", "pseudo_velocity"}) {
    SCOPED_TRACE(name);
    signal::IirFilter filter(filter_named(name));
    filter.reset_to_steady_state(9.81);
    for (int n = 0; n < 1000; ++n) {
      ASSERT_NEAR(filter.step(9.81), 9.81, 1e-12) << "n=" << n;
    }
  }
}

TEST(IirFilter, ResetToZeroRepeatsTheImpulseResponse) {
  signal::IirFilter filter(filter_named("butterworth"));
  const double first = filter.step(1.0);
  (void)filter.step(5.0);
  filter.reset_to_zero();
  EXPECT_EQ(filter.step(1.0), first);
}

TEST(IirFilter, RejectsUnnormalisedCoefficients) {
  signal::FilterCoefficients c;
  c.a = {2.0, 0.0, 0.0};
  EXPECT_THROW(signal::IirFilter{c}, std::invalid_argument);
}

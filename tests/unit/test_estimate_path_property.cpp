// A property of the whole estimate path, without DDS: whatever arrives from
// the IMU (finite, huge, subnormal, NaN, Inf, saturated runs, gaps, restarts)
// through both engines (pipeline + network), the services' checks and the
// downlink gate, no frame goes down marked valid with a value a prosthesis
// must not act on, and every invalid frame names a reason.
// Cases: GAITDDS_PROPERTY_CASES (default 40; e.g. 5000 by hand, docs/safety.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>

#include "../lib/estimate_path.hpp"
#include "../lib/plausible_calibration.hpp"
#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/offline/sim/scenarios.hpp"

using namespace gaitdds;

namespace {

constexpr std::int64_t kSampleNs = 5'000'000;

core::model::Model shipped(const char* name) {
  return core::model::load_model(std::filesystem::path(GAITDDS_MODELS_DIR) / name);
}

std::size_t property_cases() {
  const char* text = std::getenv("GAITDDS_PROPERTY_CASES");
  return text != nullptr ? std::strtoul(text, nullptr, 10) : 40;
}

// One sample of a walk; `hostile_per_mille` of them replaced by something
// hostile: a special value in one channel, or the gyroscope at full scale.
core::signal::SagittalSample perturbed(core::signal::SagittalSample s, int hostile_per_mille, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> per_mille(0, 999);
  if (per_mille(rng) >= hostile_per_mille) {
    return s;
  }
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             1e39,
                             -1e308,
                             4e-320,
                             156.9,
                             1e6,
                             34.9};
  const auto pick = static_cast<std::size_t>(per_mille(rng));
  double* channels[] = {&s.acc_long_mps2, &s.acc_ap_mps2, &s.gyro_ml_radps};
  *channels[pick % 3] = specials[pick % 9];
  return s;
}

}  // namespace

TEST(EstimatePathProperty, NoValidFrameCarriesAValueThatMustNotBeActedOn) {
  const core::model::Model estimator_model = shipped("estimator.model");
  const core::model::Model classifier_model = shipped("classifier.model");
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 3)).simulate();
  const core::online::EstimateBounds bounds;
  std::size_t valid_frames = 0, invalid_frames = 0;
  for (std::size_t c = 0; c < property_cases(); ++c) {
    std::mt19937_64 rng(c);
    test::EstimatePath path(estimator_model, classifier_model, test::plausible_device_calibration(), bounds);
    const int hostile_per_mille = std::array{0, 1, 5, 40}[c % 4];
    std::uniform_int_distribution<std::size_t> start(0, walk.size() - 1600);
    std::uniform_int_distribution<int> chance(0, 199);
    std::size_t i = start(rng);
    std::uint32_t seq = static_cast<std::uint32_t>(rng());
    for (std::size_t n = 0; n < 1500; ++n, ++i) {
      seq += hostile_per_mille > 0 && chance(rng) == 0 ? 1 + static_cast<std::uint32_t>(chance(rng) % 20) : 1;  // gaps
      const auto sample = perturbed(
          core::signal::SagittalSample::from_shank_frame(walk.acc_mps2[i], walk.gyro_radps[i]), hostile_per_mille, rng);
      const auto frame = path.answer(seq, sample, {.saturated = std::abs(sample.gyro_ml_radps) == 34.9},
                                     static_cast<std::int64_t>(n) * kSampleNs);
      ASSERT_TRUE(frame.has_value());
      const std::optional<std::string> unsafe = test::unsafe_because(*frame, bounds);
      ASSERT_FALSE(unsafe.has_value()) << *unsafe << ": case " << c << ", sample " << n << " (seq " << seq << ")";
      (frame->valid != 0 ? valid_frames : invalid_frames) += 1;
    }
  }
  EXPECT_GT(valid_frames, 0U) << "the property holds trivially if nothing is ever valid";
  std::printf("estimate path: %zu cases, %zu valid and %zu invalid frames, all safe\n", property_cases(), valid_frames,
              invalid_frames);
}

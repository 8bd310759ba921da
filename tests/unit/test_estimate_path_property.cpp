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

#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/offline/sim/scenarios.hpp"
#include "gaitdds/sensor_bridge/downlink_gate.hpp"
#include "gaitdds/service/estimate_vetting.hpp"
#include "gaitdds/service/inference_engine.hpp"
#include "test_support.hpp"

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

// What a prosthesis may be given: checked here without the gate's own code.
void expect_safe(const mcu_link::EstimateMessage& frame) {
  if (frame.valid == 0) {
    EXPECT_NE(frame.invalid_reasons, 0) << "an invalid frame without a reason";
    return;
  }
  EXPECT_EQ(frame.invalid_reasons, 0);
  EXPECT_TRUE(std::isfinite(frame.phase_percent) && frame.phase_percent >= 0.0F && frame.phase_percent < 100.0F)
      << frame.phase_percent;
  EXPECT_TRUE(std::isfinite(frame.slope_deg) && std::abs(frame.slope_deg) <= 50.0F) << frame.slope_deg;
  EXPECT_LE(frame.mode, 2);
  float sum = 0.0F;
  for (const float p : frame.mode_probabilities) {
    EXPECT_TRUE(std::isfinite(p) && p >= 0.0F && p <= 1.0F) << p;
    sum += p;
  }
  EXPECT_NEAR(sum, 1.0F, 2e-3F);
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
    const auto policy = [&](const core::model::Model& m) {
      return service::CalibrationPolicy({std::nullopt, false, true, true, false}, m.features);
    };
    service::InferenceEngine estimator({{}, {}}, estimator_model, policy(estimator_model));
    service::InferenceEngine classifier({{}, {}}, classifier_model, policy(classifier_model));
    ASSERT_TRUE(estimator.adopt_published_calibration("d", test::plausible_device_calibration()));
    ASSERT_TRUE(classifier.adopt_published_calibration("d", test::plausible_device_calibration()));
    service::EstimateVetting phase_vetting(bounds), mode_vetting(bounds);
    sensor_bridge::DownlinkGate gate(0, {}, bounds, 0);
    const int hostile_per_mille = std::array{0, 1, 5, 40}[c % 4];
    std::uniform_int_distribution<std::size_t> start(0, walk.size() - 1600);
    std::uniform_int_distribution<int> chance(0, 199);
    std::size_t i = start(rng);
    std::uint32_t seq = static_cast<std::uint32_t>(rng());
    for (std::size_t n = 0; n < 1500; ++n, ++i) {
      seq += hostile_per_mille > 0 && chance(rng) == 0 ? 1 + static_cast<std::uint32_t>(chance(rng) % 20) : 1;  // gaps
      const auto sample = perturbed(
          core::signal::SagittalSample::from_shank_frame(walk.acc_mps2[i], walk.gyro_radps[i]), hostile_per_mille, rng);
      const std::int64_t now = static_cast<std::int64_t>(n) * kSampleNs;
      gate.sample_received(seq, now, {.saturated = std::abs(sample.gyro_ml_radps) == 34.9});
      const service::InferenceStep p = estimator.step({"d", seq, sample, false, 0});
      const service::InferenceStep m = classifier.step({"d", seq, sample, false, 0});
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const bool has_p = p.outputs.size() == 3, has_m = m.outputs.size() == 3;
      const core::online::PhaseEstimateValues pv =
          has_p ? core::online::PhaseEstimateValues{core::signal::vector_to_phase({p.outputs[0], p.outputs[1]}),
                                                    p.outputs[0], p.outputs[1], p.outputs[2]}
                : core::online::PhaseEstimateValues{nan, nan, nan, nan};
      core::online::ModeEstimateValues mv{0, {nan, nan, nan}};
      if (has_m) {
        mv.probabilities = {m.outputs[0], m.outputs[1], m.outputs[2]};
        mv.mode = static_cast<int>(std::max_element(m.outputs.begin(), m.outputs.end()) - m.outputs.begin());
      }
      const auto pj = phase_vetting.judge(p.device.readiness, core::online::check_phase_estimate(pv, bounds));
      const auto mj = mode_vetting.judge(m.device.readiness, core::online::check_mode_estimate(mv, bounds));
      (void)gate.on_phase({seq, pj.status == msg::ESTIMATE_VALID, pv, pj.failed_checks}, now + 100'000);
      const auto frame = gate.on_mode({seq, mj.status == msg::ESTIMATE_VALID, mv, mj.failed_checks}, now + 200'000);
      ASSERT_TRUE(frame.has_value());
      expect_safe(*frame);
      (frame->valid != 0 ? valid_frames : invalid_frames) += 1;
      if (::testing::Test::HasFailure()) {
        FAIL() << "case " << c << ", sample " << n << " (seq " << seq << ")";
      }
    }
  }
  EXPECT_GT(valid_frames, 0U) << "the property holds trivially if nothing is ever valid";
  std::printf("estimate path: %zu cases, %zu valid and %zu invalid frames, all safe\n", property_cases(), valid_frames,
              invalid_frames);
}

// The estimator's and classifier's logic without DDS: the calibration policy
// and the inference engine, driven directly.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/model/predictor.hpp"
#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/offline/sim/scenarios.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/service/history_request_pacer.hpp"
#include "gaitdds/service/inference_config.hpp"
#include "gaitdds/service/inference_engine.hpp"
#include "test_support.hpp"

using namespace gaitdds;
using core::online::Readiness;
using service::CalibrationPolicy;
using service::DeviceStart;
using service::InferenceEngine;

namespace {

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("gaitdds_engine_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

core::model::Model estimator_model() {
  return core::model::load_model(std::filesystem::path(GAITDDS_MODELS_DIR) / "estimator.model");
}

service::InferenceInput input_at(const offline::formats::Recording& r, std::size_t i) {
  return {"left_shank", static_cast<std::uint32_t>(i),
          core::signal::SagittalSample::from_shank_frame(r.acc_mps2[i], r.gyro_radps[i]), false, 0};
}

}  // namespace

TEST(CalibrationPolicy, FileOnlineTopicAndRecalibrate) {
  const auto dir = scratch_dir("policy");
  const core::signal::FeatureConfig features;
  service::CalibrationPolicyConfig config{dir / "calibration.yaml", true, true, true, false};
  {
    CalibrationPolicy empty(config, features);  // a missing file is fine
    EXPECT_EQ(empty.start_for("left_shank").kind, DeviceStart::Kind::Online);
    empty.record_online_result("left_shank", test::plausible_device_calibration());
  }
  ASSERT_TRUE(std::filesystem::exists(dir / "calibration.yaml"));

  CalibrationPolicy from_file(config, features);
  const DeviceStart start = from_file.start_for("left_shank");
  EXPECT_EQ(start.kind, DeviceStart::Kind::FromFile);
  ASSERT_TRUE(start.calibration);
  EXPECT_EQ(start.calibration->stats.std, test::plausible_device_calibration().stats.std);
  EXPECT_EQ(from_file.to_publish_at_start().size(), 1U);
  EXPECT_EQ(from_file.start_for("right_shank").kind, DeviceStart::Kind::Online);

  config.recalibrate = true;
  CalibrationPolicy recalibrating(config, features);
  EXPECT_EQ(recalibrating.start_for("left_shank").kind, DeviceStart::Kind::Online);
  EXPECT_TRUE(recalibrating.to_publish_at_start().empty());

  config.recalibrate = false;
  config.online = false;
  EXPECT_EQ(CalibrationPolicy(config, features).start_for("right_shank").kind, DeviceStart::Kind::WaitForTopic);
}

// The files of `dir` whose name starts with `prefix`.
std::vector<std::filesystem::path> files_starting(const std::filesystem::path& dir, const std::string& prefix) {
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) {
      found.push_back(entry.path());
    }
  }
  return found;
}

TEST(CalibrationPolicy, AnUnusableFileIsKeptAsideAndEveryDeviceCalibratesOnline) {
  const auto dir = scratch_dir("policy_refused");
  service::CalibrationPolicyConfig config{dir / "calibration.yaml", false, true, true, false};
  CalibrationPolicy(config, core::signal::FeatureConfig{})
      .record_online_result("left_shank", test::plausible_device_calibration());
  const auto size = std::filesystem::file_size(dir / "calibration.yaml");
  std::filesystem::resize_file(dir / "calibration.yaml", size / 2);  // a power cut in an old, non-durable write

  const CalibrationPolicy policy(config, core::signal::FeatureConfig{});
  EXPECT_EQ(policy.start_for("left_shank").kind, DeviceStart::Kind::Online) << "online even with online: false";
  EXPECT_NE(policy.refused_file().find("calibration.yaml"), std::string::npos) << policy.refused_file();
  EXPECT_NE(policy.refused_file().find("calibrating online"), std::string::npos) << policy.refused_file();
  EXPECT_FALSE(std::filesystem::exists(dir / "calibration.yaml"));
  const auto kept = files_starting(dir, "calibration.yaml.refused-");
  ASSERT_EQ(kept.size(), 1U) << "the bad file is kept, not deleted";
  EXPECT_EQ(std::filesystem::file_size(kept[0]), size / 2);
}

TEST(CalibrationPolicy, RefusesAFileForOtherFeaturesAndNamesAFailedSave) {
  const auto dir = scratch_dir("policy_errors");
  service::CalibrationPolicyConfig config{dir / "calibration.yaml", true, true, true, false};
  CalibrationPolicy(config, core::signal::FeatureConfig{})
      .record_online_result("left_shank", test::plausible_device_calibration());
  core::signal::FeatureConfig other;
  other.lowpass_cutoff_hz = 10.0;
  const CalibrationPolicy refused(config, other);
  EXPECT_NE(refused.refused_file().find("lowpass_cutoff_hz"), std::string::npos) << refused.refused_file();
  EXPECT_EQ(refused.start_for("left_shank").kind, DeviceStart::Kind::Online);

  config.file = dir / "no-such-folder" / "calibration.yaml";
  CalibrationPolicy unsavable(config, core::signal::FeatureConfig{});
  try {
    unsavable.record_online_result("left_shank", test::plausible_device_calibration());
    FAIL() << "saving into a missing folder must fail";
  } catch (const core::io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
  }
  // Kept in memory all the same: the device stays calibrated until the service stops.
  EXPECT_EQ(unsavable.start_for("left_shank").kind, DeviceStart::Kind::Remembered);
}

TEST(InferenceEngine, IgnoresDevicesNotConfiguredAndCountsThem) {
  InferenceEngine engine({{"right_shank"}, {}}, estimator_model(),
                         CalibrationPolicy({std::nullopt, true, true, true, false}, core::signal::FeatureConfig{}));
  const service::InferenceStep step = engine.step({"left_shank", 1, {9.81, 0.0, 0.0}, false, 0});
  EXPECT_FALSE(step.known_device);
  EXPECT_EQ(engine.totals().rejected_samples, 1U);
  EXPECT_TRUE(engine.warnings().any());
}

// The engine is exactly a DevicePipeline followed by the network: the same
// readiness and the same outputs, sample for sample.
TEST(InferenceEngine, AnswersAsThePipelineAndTheNetworkDoTogether) {
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 5)).simulate();
  const core::model::Model model = estimator_model();
  const core::io::DeviceCalibration calibration = test::plausible_device_calibration();

  InferenceEngine engine({{}, {}}, model, CalibrationPolicy({std::nullopt, false, true, true, false}, model.features));
  EXPECT_TRUE(engine.adopt_published_calibration("left_shank", calibration));
  EXPECT_FALSE(engine.adopt_published_calibration("left_shank", calibration));  // unchanged

  core::online::DevicePipeline reference(core::online::DevicePipelineConfig{});
  reference.set_calibration(calibration.stats);
  core::model::SingleSamplePredictor predictor(model);
  std::vector<float> window(model.features.network_input_size());

  std::size_t valid = 0;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const service::InferenceInput input = input_at(walk, i);
    const service::InferenceStep step = engine.step(input);
    const core::online::DeviceStepResult expected = reference.step({input.seq, input.sample, false});
    ASSERT_TRUE(step.known_device);
    ASSERT_EQ(step.device.readiness, expected.readiness) << "sample " << i;
    if (expected.readiness != Readiness::Valid) {
      EXPECT_TRUE(step.outputs.empty());
      continue;
    }
    ++valid;
    reference.window().copy_flattened(window);
    const std::span<const float> outputs = predictor.predict(window);
    ASSERT_EQ(step.outputs.size(), outputs.size());
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      EXPECT_EQ(step.outputs[k], outputs[k]) << "sample " << i << " output " << k;
    }
  }
  EXPECT_GT(valid, walk.size() / 2);
}

namespace {

// The engine fed a demo walk with a smoothing window, against a reference
// pipeline, predictor and smoother fed the same: every answer must be the
// reference's average. Counts, per output, the answers that differ from the
// sample's own, and the restarts of the average after a pause.
struct SmoothingSeen {
  std::size_t samples = 0;
  std::array<std::size_t, 3> differing_from_own{};
  std::size_t restarts = 0;
};

SmoothingSeen run_against_reference_smoothing(const core::model::Model& model, std::size_t window_samples) {
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 5)).simulate();
  const core::io::DeviceCalibration calibration = test::plausible_device_calibration();
  InferenceEngine engine({{}, {}, 0, window_samples}, model,
                         CalibrationPolicy({std::nullopt, false, true, true, false}, model.features));
  EXPECT_TRUE(engine.adopt_published_calibration("left_shank", calibration));
  core::online::DevicePipeline reference(core::online::DevicePipelineConfig{});
  reference.set_calibration(calibration.stats);
  core::model::SingleSamplePredictor predictor(model);
  core::online::OutputSmoother smoother(window_samples, 3, core::online::first_averaged_output(model.kind));
  std::vector<float> window(model.features.network_input_size());

  SmoothingSeen seen;
  seen.samples = walk.size();
  bool was_valid = false;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const service::InferenceInput input = input_at(walk, i);
    const service::InferenceStep step = engine.step(input);
    const core::online::DeviceStepResult expected = reference.step({input.seq, input.sample, false});
    EXPECT_EQ(step.device.readiness, expected.readiness) << "sample " << i;
    if (expected.readiness != Readiness::Valid) {
      smoother.reset();
      seen.restarts += was_valid ? 1U : 0U;
      was_valid = false;
      continue;
    }
    was_valid = true;
    reference.window().copy_flattened(window);
    const std::span<const float> own_span = predictor.predict(window);
    const std::vector<float> own(own_span.begin(), own_span.end());
    const std::span<const float> mean = smoother.add(own);
    if (step.outputs.size() != 3U) {
      ADD_FAILURE() << "sample " << i << ": " << step.outputs.size() << " outputs";
      return seen;
    }
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(step.outputs[k], mean[k]) << "sample " << i << " output " << k;
      seen.differing_from_own[k] += std::abs(step.outputs[k] - own[k]) > 1e-6F ? 1U : 0U;
    }
  }
  return seen;
}

}  // namespace

TEST(InferenceEngine, AveragesTheClassifiersProbabilitiesOverItsSmoothingWindowAndAfreshAfterEachPause) {
  const SmoothingSeen seen = run_against_reference_smoothing(
      core::model::load_model(std::filesystem::path(GAITDDS_MODELS_DIR) / "classifier.model"), 20);  // 100 ms
  EXPECT_GT(seen.differing_from_own[0], seen.samples / 4);  // the average is not the sample's own answer
  EXPECT_GE(seen.restarts, 1U);                             // the demo walk pauses: the average started afresh
}

TEST(InferenceEngine, AveragesOnlyTheEstimatorsSlopeNeverItsPhase) {
  const SmoothingSeen seen = run_against_reference_smoothing(estimator_model(), 40);  // 200 ms
  EXPECT_EQ(seen.differing_from_own[0], 0U);
  EXPECT_EQ(seen.differing_from_own[1], 0U);
  EXPECT_GT(seen.differing_from_own[2], seen.samples / 4);
  EXPECT_GE(seen.restarts, 1U);
}

// A reload (SIGHUP) changes the network, not the devices: the next sample is
// answered by the new model from the same window, without settling again.
TEST(InferenceEngine, ReplacingTheModelKeepsTheDevicesSettledAndRefusesOtherFeatures) {
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 5)).simulate();
  const core::model::Model generic = estimator_model();
  InferenceEngine engine({{}, {}}, generic,
                         CalibrationPolicy({std::nullopt, false, true, true, false}, generic.features));
  ASSERT_TRUE(engine.adopt_published_calibration("left_shank", test::plausible_device_calibration()));
  std::size_t i = 0;
  while (i < walk.size() && engine.step(input_at(walk, i)).device.readiness != Readiness::Valid) {
    ++i;
  }
  i += 200;  // valid for a while: samples i0 + 1 .. i0 + 199
  for (std::size_t k = i - 199; k < i; ++k) {
    (void)engine.step(input_at(walk, k));
  }

  core::model::Model other_features = generic;
  other_features.features.window_length_samples += 1;
  EXPECT_THROW(engine.replace_model(other_features), std::invalid_argument);
  EXPECT_EQ(engine.model().model_id, generic.model_id);

  core::model::Model personal = generic;
  personal.model_id = "personal";
  personal.network.layers().back().bias.array() += 0.25F;
  engine.replace_model(personal);
  EXPECT_EQ(engine.model().model_id, "personal");
  core::online::DevicePipeline reference(core::online::DevicePipelineConfig{});
  reference.set_calibration(test::plausible_device_calibration().stats);
  for (std::size_t k = 0; k <= i; ++k) {
    (void)reference.step({static_cast<std::uint32_t>(k), input_at(walk, k).sample, false});
  }
  const service::InferenceStep step = engine.step(input_at(walk, i));
  ASSERT_EQ(step.device.readiness, Readiness::Valid) << "a reload must not unsettle the device";
  std::vector<float> window(personal.features.network_input_size());
  reference.window().copy_flattened(window);
  core::model::SingleSamplePredictor personal_predictor(personal), generic_predictor(generic);
  const std::vector<float> expected = [&] {
    const std::span<const float> out = personal_predictor.predict(window);
    return std::vector<float>(out.begin(), out.end());
  }();
  const std::span<const float> before = generic_predictor.predict(window);
  ASSERT_EQ(step.outputs.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(step.outputs[k], expected[k]) << "output " << k;
  }
  EXPECT_NE(step.outputs[0], before[0]) << "the new model answers, not the old one";
}

TEST(InferenceEngine, OnlineCalibrationCompletesSavesAndIsStamped) {
  const auto dir = scratch_dir("online");
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 6)).simulate();
  const core::model::Model model = estimator_model();
  InferenceEngine engine({{}, {}}, model,
                         CalibrationPolicy({dir / "calibration.yaml", true, true, true, false}, model.features));
  std::optional<core::io::DeviceCalibration> completed;
  for (std::size_t i = 0; i < walk.size() && !completed; ++i) {
    service::InferenceInput input = input_at(walk, i);
    input.wall_time_ns = 1'700'000'000'000'000'000 + static_cast<std::int64_t>(i);
    completed = engine.step(input).calibration_to_publish;
    if (completed) {
      EXPECT_EQ(completed->computed_unix_ns, input.wall_time_ns);
    }
  }
  ASSERT_TRUE(completed) << "a level walk of " << walk.size() << " samples must complete online calibration";
  EXPECT_EQ(completed->source, "online");
  EXPECT_EQ(core::io::load_calibration_file(dir / "calibration.yaml").devices.count("left_shank"), 1U);
}

namespace {

constexpr std::int64_t kSampleNs = 5'000'000;
constexpr std::int64_t kIdleNs = 5'000'000'000;

// Steps `count` samples of the walk from `first`, arriving every 5 ms from
// `first_ns`; returns how many were answered valid and the last published calibration.
struct Stepped {
  std::size_t valid = 0;
  std::optional<core::io::DeviceCalibration> published;
  std::size_t publications = 0;
};
Stepped step_walk(InferenceEngine& engine, const offline::formats::Recording& walk, std::size_t first,
                  std::size_t count, std::int64_t first_ns) {
  Stepped stepped;
  for (std::size_t i = first; i < first + count && i < walk.size(); ++i) {
    service::InferenceInput input = input_at(walk, i);
    input.monotonic_ns = first_ns + static_cast<std::int64_t>(i - first) * kSampleNs;
    const service::InferenceStep step = engine.step(input);
    stepped.valid += step.device.readiness == Readiness::Valid ? 1 : 0;
    if (step.calibration_to_publish) {
      stepped.published = step.calibration_to_publish;
      ++stepped.publications;
    }
  }
  return stepped;
}

}  // namespace

// A device that stops sending is forgotten after idle_release_ns (its
// filters, window and counters), so an engine serving devices that come
// and go does not grow; one that comes back starts from the calibration it
// had and says so, so the topic gets it again (its instance was given up).
TEST(InferenceEngine, AnIdleDeviceIsReleasedAndComesBackWithItsOnlineCalibration) {
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 6)).simulate();
  const core::model::Model model = estimator_model();
  InferenceEngine engine({{}, {}, kIdleNs}, model,
                         CalibrationPolicy({std::nullopt, true, true, true, false}, model.features));
  const std::size_t first_walk = walk.size() / 2;
  const Stepped before = step_walk(engine, walk, 0, first_walk, 1);
  ASSERT_TRUE(before.published) << "the first half of the walk must complete online calibration";
  EXPECT_EQ(before.published->source, "online");
  ASSERT_GT(before.valid, 0U);
  const std::int64_t last_ns = 1 + static_cast<std::int64_t>(first_walk - 1) * kSampleNs;

  EXPECT_TRUE(engine.release_idle_devices(last_ns + kIdleNs - 1).empty());
  EXPECT_EQ(engine.release_idle_devices(last_ns + kIdleNs), std::vector<std::string>{"left_shank"});
  EXPECT_EQ(engine.totals().released_devices, 1U);
  EXPECT_TRUE(engine.device_summary().find("left_shank") == std::string::npos) << engine.device_summary();

  const Stepped after = step_walk(engine, walk, first_walk, walk.size() - first_walk, last_ns + 2 * kIdleNs);
  ASSERT_EQ(after.publications, 1U) << "the remembered calibration is published once, with the first sample back";
  EXPECT_EQ(after.published->stats.mean, before.published->stats.mean);
  EXPECT_EQ(after.published->source, "online");
  EXPECT_GT(after.valid, 0U) << "valid again after settling, without calibrating a second time";
}

// The classifier's case: a calibration adopted from gait/calibration is
// remembered across a release, since the estimator may still serve the
// device and will not publish it again.
TEST(InferenceEngine, AReleasedDeviceKeepsTheCalibrationItAdoptedAndOneWithoutSamplesIsKept) {
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 5)).simulate();
  const core::model::Model model = estimator_model();
  InferenceEngine engine({{}, {}, kIdleNs}, model,
                         CalibrationPolicy({std::nullopt, false, false, true, false}, model.features));
  ASSERT_TRUE(engine.adopt_published_calibration("left_shank", test::plausible_device_calibration()));
  ASSERT_TRUE(engine.adopt_published_calibration("right_shank", test::plausible_device_calibration()));
  const std::size_t half = walk.size() / 2;
  ASSERT_GT(step_walk(engine, walk, 0, half, 1).valid, 0U);

  EXPECT_EQ(engine.release_idle_devices(std::int64_t{1} << 62), std::vector<std::string>{"left_shank"})
      << "right_shank never sent a sample: its adopted calibration waits for it";
  const Stepped after = step_walk(engine, walk, half, walk.size() - half, std::int64_t{1} << 62);
  EXPECT_GT(after.valid, 0U) << "valid again with the adopted calibration, no new gait/calibration needed";
}

TEST(InferenceEngine, ReleasingIsOffWithoutAnIdleTimeAndTheTotalsNeverGoBack) {
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 5)).simulate();
  const core::model::Model model = estimator_model();
  InferenceEngine never({{}, {}, 0}, model, CalibrationPolicy({std::nullopt, true, true, true, false}, model.features));
  (void)step_walk(never, walk, 0, 100, 1);
  EXPECT_TRUE(never.release_idle_devices(std::int64_t{1} << 62).empty());

  InferenceEngine engine({{}, {}, kIdleNs}, model,
                         CalibrationPolicy({std::nullopt, true, true, true, false}, model.features));
  for (std::size_t i = 0; i < 400; i += (i == 100 ? 20 : 1)) {  // a gap of 19 samples at 100
    service::InferenceInput input = input_at(walk, i);
    input.monotonic_ns = 1 + static_cast<std::int64_t>(i) * kSampleNs;
    (void)engine.step(input);
  }
  const service::InferenceTotals before = engine.totals();
  ASSERT_EQ(before.sequence_gaps, 1U);
  ASSERT_EQ(engine.release_idle_devices(std::int64_t{1} << 62).size(), 1U);
  EXPECT_EQ(engine.totals().sequence_gaps, before.sequence_gaps);
  EXPECT_EQ(engine.totals().rejected_samples, before.rejected_samples);
  EXPECT_EQ(engine.device_count(), 0U);
}

namespace {

service::InferenceServiceConfig config_for(const std::filesystem::path& model_path) {
  service::InferenceServiceConfig config;
  config.model_path = model_path;
  return config;
}

std::string startup_error(const service::InferenceServiceConfig& config, core::model::ModelKind kind) {
  try {
    (void)service::load_checked_model(config, kind);
  } catch (const service::StartupError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ModelContract, AClassifierWithAnotherClassOrderIsRefusedNamingTheFile) {
  const auto dir = scratch_dir("contract_order");
  core::model::Model classifier =
      core::model::load_model(std::filesystem::path(GAITDDS_MODELS_DIR) / "classifier.model");
  EXPECT_EQ(startup_error(config_for(std::filesystem::path(GAITDDS_MODELS_DIR) / "classifier.model"),
                          core::model::ModelKind::Classifier),
            "");
  classifier.output_names = {"SA", "LW", "SD"};
  core::model::save_model(classifier, dir / "swapped.model");
  EXPECT_EQ(
      startup_error(config_for(dir / "swapped.model"), core::model::ModelKind::Classifier),
      (dir / "swapped.model").string() + ": outputs: [SA, LW, SD], this service reads [LW, SA, SD] in this order");
}

TEST(ModelContract, EachServiceAveragesOnlyItsOwnOutputs) {
  const std::filesystem::path models(GAITDDS_MODELS_DIR);
  service::InferenceServiceConfig config = config_for(models / "estimator.model");
  config.mode_smoothing_ms = 100;
  EXPECT_EQ(startup_error(config, core::model::ModelKind::Estimator),
            "mode_smoothing_ms: only the classifier averages mode probabilities; the estimator's slope is averaged by "
            "slope_smoothing_ms (set 0 or leave it out)");
  config.model_path = models / "classifier.model";
  EXPECT_EQ(startup_error(config, core::model::ModelKind::Classifier), "");

  config.mode_smoothing_ms = 0;
  config.slope_smoothing_ms = 200;
  EXPECT_EQ(startup_error(config, core::model::ModelKind::Classifier),
            "slope_smoothing_ms: only the estimator averages its slope; the classifier's probabilities are averaged by "
            "mode_smoothing_ms (set 0 or leave it out)");
  config.model_path = models / "estimator.model";
  EXPECT_EQ(startup_error(config, core::model::ModelKind::Estimator), "");
}

TEST(ModelContract, AnEstimatorWithTwoOutputsIsRefused) {
  const auto dir = scratch_dir("contract_count");
  core::model::Model m = estimator_model();
  core::nn::Architecture two = core::nn::Architecture::estimator();
  two.layers.back().units = 2;
  m.network = core::nn::Mlp<float>(two);
  m.network.initialize_glorot_uniform(1);
  m.output_names = {"phase_x", "phase_y"};
  m.scaling = core::model::OutputScaling::identity(2);
  core::model::save_model(m, dir / "two.model");
  EXPECT_NE(startup_error(config_for(dir / "two.model"), core::model::ModelKind::Estimator)
                .find("two.model: outputs: [phase_x, phase_y], this service reads [phase_x, phase_y, slope_deg]"),
            std::string::npos);
}

// A restarted engine asks for history while it settles, and the bridge's
// samples settle it at once: its estimates are then those of an engine
// that never stopped.
TEST(InferenceEngine, AWarmStartFromTheBridgesHistoryAnswersAsAnEngineThatNeverStopped) {
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 5)).simulate();
  const core::model::Model model = estimator_model();
  const core::io::DeviceCalibration calibration = test::plausible_device_calibration();
  const auto make_engine = [&] {
    auto engine =
        std::make_unique<InferenceEngine>(InferenceEngine::Settings{{}, {}}, model,
                                          CalibrationPolicy({std::nullopt, false, true, true, false}, model.features));
    engine->adopt_published_calibration("left_shank", calibration);
    return engine;
  };
  const auto never_stopped = make_engine();
  for (std::size_t i = 0; i < 9000; ++i) {
    never_stopped->step(input_at(walk, i));
  }
  const auto restarted = make_engine();
  const service::InferenceStep first = restarted->step(input_at(walk, 9000));
  EXPECT_TRUE(first.wants_history);
  EXPECT_EQ(first.device.readiness, Readiness::InputGap);
  never_stopped->step(input_at(walk, 9000));

  std::vector<service::InferenceInput> history;
  for (std::size_t i = 9000 - 3000; i <= 9000; ++i) {
    history.push_back(input_at(walk, i));
  }
  EXPECT_EQ(restarted->warm_start("right_shank", history), 0U) << "a device it has never seen";
  EXPECT_EQ(restarted->warm_start("left_shank", history), 3001U);
  EXPECT_EQ(restarted->totals().warm_starts, 1U);
  EXPECT_NE(restarted->device_summary().find("1 warm start from the bridge's history"), std::string::npos);
  for (std::size_t i = 9001; i < 9200; ++i) {
    const service::InferenceStep expected = never_stopped->step(input_at(walk, i));
    const service::InferenceStep got = restarted->step(input_at(walk, i));
    ASSERT_FALSE(got.wants_history);
    ASSERT_EQ(got.device.readiness, expected.device.readiness) << i;
    for (std::size_t k = 0; k < got.outputs.size(); ++k) {
      ASSERT_NEAR(got.outputs[k], expected.outputs[k], 1e-4) << "sample " << i << " output " << k;
    }
  }
  EXPECT_EQ(restarted->warm_start("left_shank", history), 0U) << "settled: not needed";
}

TEST(HistoryRequestPacer, AsksAtOnceThenAgainOnlyAfterTheRetryPeriodPerDevice) {
  service::HistoryRequestPacer pacer(200);
  EXPECT_TRUE(pacer.due("left_shank", 1000));
  EXPECT_FALSE(pacer.due("left_shank", 1100));
  EXPECT_TRUE(pacer.due("right_shank", 1100));
  EXPECT_FALSE(pacer.due("left_shank", 1199));
  EXPECT_TRUE(pacer.due("left_shank", 1200));
  EXPECT_EQ(pacer.requests(), 3U);
}

// A walk that starts in motion, mid-stride (the sensor switched on while
// walking, or a service started then, without the bridge's history): nothing
// is valid before 3 s of samples; the first half second of valid answers is
// within 1.5 points of the steady phase error (a start mid-swing: its
// pseudo-integrators start furthest from the walker's state), every later
// half second within 0.5 points.
TEST(InferenceEngine, AWalkStartingMidStrideIsNearTheSteadyErrorOnceValid) {
  offline::sim::Scenario scenario;
  scenario.segments = {{offline::formats::ModeLabel::NotWalking, 2.0, 30.0},
                       {offline::formats::ModeLabel::LevelWalking, 40.0, 30.0}};
  const auto walk = offline::sim::GaitSimulator(scenario).simulate();
  const core::model::Model model = estimator_model();
  core::io::DeviceCalibration calibration = test::plausible_device_calibration();
  calibration.stats = offline::training::level_walking_normalization(walk, model.features, 258, 1000);
  constexpr std::size_t kSettleSamples = 600;  // restart_settle_s at 200 Hz
  constexpr std::size_t kBinSamples = 100;     // 0.5 s
  struct Errors {
    std::size_t first_valid = 0;            // samples after the first
    std::vector<double> abs_error_per_bin;  // bin k: samples first_valid + k·100 on
    std::vector<std::size_t> n_per_bin;
    [[nodiscard]] double mae(std::size_t from_bin, std::size_t to_bin) const {
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t b = from_bin; b < to_bin; ++b) {
        sum += abs_error_per_bin[b];
        n += n_per_bin[b];
      }
      return sum / static_cast<double>(n);
    }
  };
  const auto errors_from = [&](std::size_t first) {
    InferenceEngine engine({{}, {}}, model,
                           CalibrationPolicy({std::nullopt, false, true, true, false}, model.features));
    engine.adopt_published_calibration("left_shank", calibration);
    Errors e{walk.size(), std::vector<double>(walk.size() / kBinSamples),
             std::vector<std::size_t>(walk.size() / kBinSamples)};
    for (std::size_t i = first; i < walk.size(); ++i) {
      service::InferenceInput input = input_at(walk, i);
      input.seq = static_cast<std::uint32_t>(i - first);
      const service::InferenceStep step = engine.step(input);
      if (step.device.readiness != Readiness::Valid || !std::isfinite(walk.phase_percent[i])) {
        continue;
      }
      e.first_valid = std::min(e.first_valid, i - first);
      const std::size_t bin = (i - first - e.first_valid) / kBinSamples;
      const double estimate = core::signal::vector_to_phase({step.outputs[0], step.outputs[1]});
      e.abs_error_per_bin[bin] += core::signal::circular_phase_error(estimate, walk.phase_percent[i]);
      ++e.n_per_bin[bin];
    }
    return e;
  };
  const double steady_mae = errors_from(0).mae(34, 74);  // about 20-40 s of the walk
  for (const double stride_fraction : {0.1, 0.35, 0.6, 0.85}) {
    const auto first = static_cast<std::size_t>((10.0 + stride_fraction * scenario.subject.stride_s) * 200.0);
    const Errors in_motion = errors_from(first);
    std::printf("start at %.0f %% of a stride: first valid after %zu samples; phase MAE per 0.5 s from there:",
                100.0 * stride_fraction, in_motion.first_valid + 1);
    for (std::size_t b = 0; b < 8; ++b) {
      std::printf(" %.2f", in_motion.mae(b, b + 1));
    }
    std::printf(" (steady %.2f %%)\n", steady_mae);
    EXPECT_GE(in_motion.first_valid + 1, kSettleSamples) << "valid before 3 s of samples";
    EXPECT_LT(in_motion.mae(0, 1), steady_mae + 1.5) << "the first half second of valid answers";
    for (std::size_t b = 1; b < 14; ++b) {
      EXPECT_LT(in_motion.mae(b, b + 1), steady_mae + 0.5) << "half second " << b << " of valid answers";
    }
  }
}

#include <gtest/gtest.h>

#include <fstream>

#include "gaitdds/sensor_bridge/bridge_config.hpp"
#include "gaitdds/service/inference_config.hpp"
#include "test_support.hpp"

using gaitdds::test::expect_one_line_mentioning;
using namespace gaitdds;

namespace {

class ServiceConfigTest : public gaitdds::test::TempDirTest {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  template <typename Load>
  std::string error_of(Load load, const std::string& text) {
    try {
      (void)load(write("config.yaml", text));
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  }
  static std::string bridge_error(ServiceConfigTest& t, const std::string& text) {
    return t.error_of([](const auto& p) { return sensor_bridge::load_bridge_config(p); }, text);
  }
  static std::string inference_error(ServiceConfigTest& t, const std::string& text) {
    return t.error_of([](const auto& p) { return service::load_inference_config(p); }, text);
  }
};

constexpr const char* kDevices = "devices:\n  - {index: 0, device_id: left_shank}\n";

}  // namespace

TEST_F(ServiceConfigTest, TheShippedConfigurationsLoad) {
  const std::filesystem::path deploy = GAITDDS_DEPLOY_DIR;
  const auto bridge = sensor_bridge::load_bridge_config(deploy / "config/sensor_bridge.yaml");
  ASSERT_TRUE(bridge.serial.has_value());
  EXPECT_EQ(bridge.devices.size(), 1U);
  EXPECT_EQ(bridge.downlink.deadline, std::chrono::milliseconds(10));
  EXPECT_TRUE(std::filesystem::exists(bridge.common.dds.profiles_file));
  const auto estimator = service::load_inference_config(deploy / "config/estimator.yaml");
  EXPECT_TRUE(std::filesystem::exists(estimator.model_path));
  EXPECT_TRUE(estimator.online_calibration);
  const auto classifier = service::load_inference_config(deploy / "config/classifier.yaml");
  EXPECT_FALSE(classifier.online_calibration);
  EXPECT_TRUE(classifier.follow_calibration_topic);
  EXPECT_EQ(classifier.calibration_source_service, "estimator");
}

TEST_F(ServiceConfigTest, TheBridgeBatchesOnlyWhenAsked) {
  const std::string serial = "link: {serial: {device: /dev/ttyACM0}}\n";
  EXPECT_FALSE(sensor_bridge::load_bridge_config(write("one.yaml", serial + kDevices)).batch_topics);
  EXPECT_TRUE(sensor_bridge::load_bridge_config(write("batches.yaml", serial + kDevices + "batch_topics: true\n"))
                  .batch_topics);
  expect_one_line_mentioning(bridge_error(*this, serial + kDevices + "batch_topics: sometimes\n"),
                             "batch_topics: has the wrong type");
}

TEST_F(ServiceConfigTest, BridgeConfigurationErrorsNameFileAndField) {
  const std::string serial = "link: {serial: {device: /dev/ttyACM0}}\n";
  expect_one_line_mentioning(bridge_error(*this, kDevices), "link: missing");
  expect_one_line_mentioning(bridge_error(*this, "link: {}\n" + std::string(kDevices)),
                             "link: needs exactly one of serial: or udp:");
  expect_one_line_mentioning(bridge_error(*this, serial), "devices: missing");
  expect_one_line_mentioning(
      bridge_error(*this, serial + "devices:\n  - {index: 0, device_id: a}\n  - {index: 0, device_id: b}\n"),
      "devices[1].index: used by two devices");
  expect_one_line_mentioning(bridge_error(*this, serial + "devices:\n  - {index: 300, device_id: a}\n"),
                             "devices[0].index: must be 0..255");
  expect_one_line_mentioning(
      bridge_error(*this, serial + "devices:\n  - {index: 0, device_id: a, mounting: {anterior: +x, proximal: +y, "
                                   "right: -z}}\n"),
      "devices[0].mounting");
  expect_one_line_mentioning(bridge_error(*this, serial + "devices:\n  - {index: 0, device_id: a, acc_range_g: 0}\n"),
                             "devices[0].acc_range_g");
  expect_one_line_mentioning(bridge_error(*this, serial + kDevices + "downlink: {deadline_ms: -1}\n"),
                             "downlink.deadline_ms: must be 1..50 ms, got -1");
  expect_one_line_mentioning(bridge_error(*this, serial + kDevices + "downlink: {max_age_ms: 60000}\n"),
                             "downlink.max_age_ms: must be 1..50 ms, got 60000");
  expect_one_line_mentioning(bridge_error(*this, serial + kDevices + "estimate_checks: {slope_limit_deg: 90}\n"),
                             "estimate_checks.slope_limit_deg: must be in (0, 60]");
  expect_one_line_mentioning(bridge_error(*this, serial + kDevices + "imu_history_s: 30\n"),
                             "imu_history_s: must be 0 (none) to 20 s");
  expect_one_line_mentioning(
      bridge_error(*this, serial + kDevices + "imu_history_s: 20\ndownlink: {sample_rate_hz: 400}\n"),
      "imu_history_s: more than the 4000 samples");
  expect_one_line_mentioning(bridge_error(*this, serial + kDevices + "downlnk: {}\n"), "downlnk: unknown field");
  expect_one_line_mentioning(bridge_error(*this, serial + kDevices + "dds: {domain_id: 500}\n"),
                             "dds.domain_id: must be 0..232");
  expect_one_line_mentioning(
      bridge_error(*this, serial + "devices:\n  - {index: 0, device_id: " + std::string(33, 'x') + "}\n"),
      "devices[0].device_id: must be 1..32 characters");
}

TEST_F(ServiceConfigTest, InferenceConfigurationErrorsNameFileAndField) {
  expect_one_line_mentioning(inference_error(*this, "log_level: info\n"), "model: missing");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\ncalibration: {online_walking_s: 1}\n"),
                             "calibration.online_walking_s: must be at least 2 s");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\ncalibration: {follow_from: ''}\n"),
                             "calibration.follow_from: must name the service");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\ngaps: {max_bridged_samples: 100}\n"),
                             "gaps.max_bridged_samples");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\nstandstill: {quiet_duration_s: 0}\n"),
                             "standstill.quiet_duration_s: must be in (0, 5]");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\nfeatures: {window_length_samples: 0}\n"),
                             "features");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\nmodle: x\n"), "modle: unknown field");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\nidle_release_s: 2\n"),
                             "idle_release_s: must be 0 (never release) or 5..86400 s");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\nidle_release_s: 60\nidle_release_s: 0\n"),
                             "idle_release_s: given twice");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\nmode_smoothing_ms: -5\n"),
                             "mode_smoothing_ms: must be 0 (per sample) to 1000 ms");
  expect_one_line_mentioning(inference_error(*this, "model: m.model\nslope_smoothing_ms: 1500\n"),
                             "slope_smoothing_ms: must be 0 (per sample) to 1000 ms");
}

TEST_F(ServiceConfigTest, AModelThatDoesNotFitTheServiceIsAStartupError) {
  const std::filesystem::path models = GAITDDS_MODELS_DIR;
  service::InferenceServiceConfig config;
  config.model_path = models / "estimator.model";
  try {
    (void)service::load_checked_model(config, core::model::ModelKind::Classifier);
    FAIL() << "no error";
  } catch (const service::StartupError& e) {
    expect_one_line_mentioning(e.what(), "kind: the model is 'estimator', this service needs 'classifier'");
  }
  config.pipeline.features.sample_rate_hz = 100.0;
  try {
    (void)service::load_checked_model(config, core::model::ModelKind::Estimator);
    FAIL() << "no error";
  } catch (const service::StartupError& e) {
    expect_one_line_mentioning(e.what(), "sample_rate_hz");
  }
  config.model_path = dir_ / "absent.model";
  EXPECT_THROW((void)service::load_checked_model(config, core::model::ModelKind::Estimator), service::StartupError);
}

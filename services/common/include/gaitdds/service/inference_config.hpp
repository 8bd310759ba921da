#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/online/device_pipeline.hpp"
#include "gaitdds/core/online/estimate_checks.hpp"
#include "gaitdds/service/service_config.hpp"

namespace gaitdds::service {

// The YAML configuration of the estimator and the classifier
// (docs/services.md lists every field).
struct InferenceServiceConfig {
  CommonServiceConfig common;
  std::filesystem::path model_path;
  std::set<std::string> devices;  // empty: every device that publishes on gait/imu
  double idle_release_s = 60.0;   // a device silent this long is released (0: never)
  // The classifier's mode probabilities averaged over this long (0: per
  // sample). The estimator refuses anything but 0.
  double mode_smoothing_ms = 0.0;
  // The estimator's slope averaged over this long (0: per sample); its phase
  // is never averaged. The classifier refuses anything but 0.
  double slope_smoothing_ms = 0.0;
  core::online::DevicePipelineConfig pipeline;
  core::online::EstimateBounds estimate_bounds;  // what a VALID estimate must satisfy

  std::optional<std::filesystem::path> calibration_file;  // loaded at start; online results saved here
  bool online_calibration = true;                         // calibrate online when a device has no calibration
  bool publish_calibration = true;                        // put our calibrations on gait/calibration
  bool follow_calibration_topic = true;                   // use calibrations other services publish
  std::string calibration_source_service = "estimator";   // ... but only those of this service's participants
  bool recalibrate = false;  // ignore the file and calibrate online (command line --recalibrate)
};

// Throws core::io::ConfigError ("<file>: <field>: <problem>").
[[nodiscard]] InferenceServiceConfig load_inference_config(const std::filesystem::path& path);

// Loads the model and checks it against the configuration; throws
// StartupError naming the model file and the first mismatch.
[[nodiscard]] core::model::Model load_checked_model(const InferenceServiceConfig& config,
                                                    core::model::ModelKind expected_kind);

}  // namespace gaitdds::service

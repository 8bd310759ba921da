#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <filesystem>
#include <optional>
#include <string>

#include "gaitdds/core/io/calibration_file.hpp"
#include "gaitdds/core/signal/feature_config.hpp"

namespace gaitdds::service {

// Converts between the gait/calibration message and the core's statistics.
[[nodiscard]] msg::Calibration to_message(const std::string& device_id, const core::io::DeviceCalibration& calibration);
// std::nullopt when the message's statistics do not validate (a broken
// publisher must not poison this service's normalisation).
[[nodiscard]] std::optional<core::io::DeviceCalibration> from_message(const msg::Calibration& message);

// The calibration file of one service: loaded at start, rewritten whenever a
// device's calibration changes so that the next start uses it.
class CalibrationFile {
 public:
  // Throws core::io::ConfigError when an existing file is broken or was
  // computed for other features than `model_features`. A missing file is fine.
  CalibrationFile(std::optional<std::filesystem::path> path, const core::signal::FeatureConfig& model_features);

  [[nodiscard]] const core::io::CalibrationSet& contents() const { return set_; }
  // Records and saves; returns "" or the one-line reason saving failed.
  std::string update(const std::string& device_id, const core::io::DeviceCalibration& calibration);

 private:
  std::optional<std::filesystem::path> path_;
  core::io::CalibrationSet set_;
};

}  // namespace gaitdds::service

#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitdds/core/io/calibration_file.hpp"
#include "gaitdds/core/signal/feature_config.hpp"

namespace gaitdds::service {

// Where a service's per-device normalisation comes from, and where it goes.
// The one owner of calibration in the estimator and the classifier:
//  * file: calibration.file is read at start; a device it lists starts
//    calibrated, unless `recalibrate` (command line --recalibrate) says to
//    ignore the file;
//  * online: a device without a calibration from the file calibrates from
//    its first level walking (online_calibration), and the result is saved
//    to the file;
//  * topic: calibrations other services publish on gait/calibration are
//    followed (follow_topic), ours are published (publish).
struct CalibrationPolicyConfig {
  std::optional<std::filesystem::path> file;
  bool online = true;
  bool publish = true;
  bool follow_topic = true;
  bool recalibrate = false;
};

// How a device seen for the first time starts.
struct DeviceStart {
  // Remembered: this run calibrated it (online or from gait/calibration)
  // before it was released for being idle.
  enum class Kind { FromFile, Remembered, Online, WaitForTopic };
  Kind kind = Kind::WaitForTopic;
  std::optional<core::io::DeviceCalibration> calibration;  // for FromFile and Remembered
};

class CalibrationPolicy {
 public:
  // Reads the file if it exists. A file that cannot be used (unreadable,
  // malformed, or computed for other features than `model_features`) does
  // not stop the service: it is renamed to <file>.refused-<UTC time>, every
  // device calibrates online, and refused_file() says why.
  CalibrationPolicy(CalibrationPolicyConfig config, const core::signal::FeatureConfig& model_features);

  // Also for a device that was released after being idle and came back.
  [[nodiscard]] DeviceStart start_for(const std::string& device_id) const;
  // The file's calibrations, to publish at start (none with recalibrate or
  // when not publishing).
  [[nodiscard]] std::vector<std::pair<std::string, core::io::DeviceCalibration>> to_publish_at_start() const;
  // An online calibration finished: remember it and save the file. Throws
  // core::io::ConfigError naming the file when saving fails; the
  // calibration is kept in memory either way.
  void record_online_result(const std::string& device_id, const core::io::DeviceCalibration& calibration);
  // A calibration adopted from gait/calibration: a device that is released
  // and comes back starts with it (kept in memory, not saved, not published).
  void remember_adopted(const std::string& device_id, const core::io::DeviceCalibration& calibration);

  [[nodiscard]] bool publishes() const { return config_.publish; }
  [[nodiscard]] bool follows_topic() const { return config_.follow_topic; }
  [[nodiscard]] const std::optional<std::filesystem::path>& file() const { return config_.file; }
  // Why the file was refused at start and where it was moved; empty if it was not.
  [[nodiscard]] const std::string& refused_file() const { return refused_file_; }

 private:
  void refuse_file(const std::string& reason, const core::signal::FeatureConfig& model_features);

  CalibrationPolicyConfig config_;
  core::io::CalibrationSet known_;
  // This run's calibrations, online or adopted, newest per device: used even with recalibrate.
  std::map<std::string, core::io::DeviceCalibration> learned_this_run_;
  std::string refused_file_;
};

}  // namespace gaitdds::service

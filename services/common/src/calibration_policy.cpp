#include "gaitdds/service/calibration_policy.hpp"

#include <ctime>
#include <system_error>

namespace gaitdds::service {

CalibrationPolicy::CalibrationPolicy(CalibrationPolicyConfig config, const core::signal::FeatureConfig& model_features)
    : config_(std::move(config)) {
  known_.features = model_features;
  if (!config_.file || !std::filesystem::exists(*config_.file)) {
    return;
  }
  try {
    known_ = core::io::load_calibration_file(*config_.file);
    core::io::check_calibration_matches(known_, model_features, *config_.file);
  } catch (const core::io::ConfigError& e) {
    refuse_file(e.what(), model_features);
  }
}

void CalibrationPolicy::refuse_file(const std::string& reason, const core::signal::FeatureConfig& model_features) {
  known_ = {};
  known_.features = model_features;
  config_.online = true;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  std::filesystem::path kept = *config_.file;
  kept += std::string(".refused-") + stamp;
  std::error_code error;
  std::filesystem::rename(*config_.file, kept, error);
  refused_file_ = reason + (error ? "; could not move it aside: " + error.message() : "; kept as " + kept.string()) +
                  "; calibrating online";
}

DeviceStart CalibrationPolicy::start_for(const std::string& device_id) const {
  if (const auto learned = learned_this_run_.find(device_id); learned != learned_this_run_.end()) {
    return {DeviceStart::Kind::Remembered, learned->second};
  }
  if (const auto it = known_.devices.find(device_id); it != known_.devices.end() && !config_.recalibrate) {
    return {DeviceStart::Kind::FromFile, it->second};
  }
  return {config_.online ? DeviceStart::Kind::Online : DeviceStart::Kind::WaitForTopic, std::nullopt};
}

std::vector<std::pair<std::string, core::io::DeviceCalibration>> CalibrationPolicy::to_publish_at_start() const {
  if (!config_.publish || config_.recalibrate) {
    return {};
  }
  return {known_.devices.begin(), known_.devices.end()};
}

void CalibrationPolicy::record_online_result(const std::string& device_id,
                                             const core::io::DeviceCalibration& calibration) {
  known_.devices[device_id] = calibration;
  learned_this_run_[device_id] = calibration;
  if (config_.file) {
    core::io::save_calibration_file(known_, *config_.file);
  }
}

void CalibrationPolicy::remember_adopted(const std::string& device_id, const core::io::DeviceCalibration& calibration) {
  learned_this_run_[device_id] = calibration;
}

}  // namespace gaitdds::service

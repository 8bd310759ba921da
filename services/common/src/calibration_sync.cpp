#include "gaitdds/service/calibration_sync.hpp"

namespace gaitdds::service {

msg::Calibration to_message(const std::string& device_id, const core::io::DeviceCalibration& calibration) {
  msg::Calibration message;
  message.device_id(device_id);
  std::copy(calibration.stats.mean.begin(), calibration.stats.mean.end(), message.feature_mean().begin());
  std::copy(calibration.stats.std.begin(), calibration.stats.std.end(), message.feature_std().begin());
  message.source(calibration.source == "online" ? msg::CALIBRATION_ONLINE : msg::CALIBRATION_FROM_FILE);
  message.samples_used(static_cast<std::uint32_t>(calibration.stats.samples_used));
  message.computed_host_time_ns(calibration.computed_unix_ns);
  return message;
}

std::optional<core::io::DeviceCalibration> from_message(const msg::Calibration& message) {
  if (message.source() != msg::CALIBRATION_ONLINE && message.source() != msg::CALIBRATION_FROM_FILE) {
    return std::nullopt;  // a default-initialised or foreign message
  }
  core::io::DeviceCalibration calibration;
  std::copy(message.feature_mean().begin(), message.feature_mean().end(), calibration.stats.mean.begin());
  std::copy(message.feature_std().begin(), message.feature_std().end(), calibration.stats.std.begin());
  calibration.stats.samples_used = message.samples_used();
  calibration.source = message.source() == msg::CALIBRATION_ONLINE ? "online" : "file";
  calibration.computed_unix_ns = message.computed_host_time_ns();
  try {
    calibration.stats.validate();
  } catch (const core::signal::NormalizationError&) {
    return std::nullopt;
  }
  return calibration;
}

}  // namespace gaitdds::service

#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <optional>
#include <string>

#include "gaitdds/core/io/calibration_file.hpp"

namespace gaitdds::service {

// Converts between the gait/calibration message and the core's statistics.
[[nodiscard]] msg::Calibration to_message(const std::string& device_id, const core::io::DeviceCalibration& calibration);
// std::nullopt when the message's statistics do not validate (a broken
// publisher must not poison this service's normalisation).
[[nodiscard]] std::optional<core::io::DeviceCalibration> from_message(const msg::Calibration& message);

}  // namespace gaitdds::service

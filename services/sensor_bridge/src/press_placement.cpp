#include "gaitdds/sensor_bridge/press_placement.hpp"

#include <cmath>

namespace gaitdds::sensor_bridge {

std::optional<std::uint32_t> PressPlacement::sample_of_press(std::uint64_t press_time_us) const {
  if (!latest_) {
    return std::nullopt;
  }
  const double offset_us = static_cast<double>(press_time_us) - static_cast<double>(latest_->mcu_time_us);
  const double samples = std::round(offset_us / period_us_);
  const double seq = static_cast<double>(latest_->seq) + samples;
  if (seq < 0.0) {
    return 0U;
  }
  return seq > 4294967295.0 ? 4294967295U : static_cast<std::uint32_t>(seq);
}

}  // namespace gaitdds::sensor_bridge

#pragma once

#include <gaitdds/msg/gaitdds.h>  // the generated types only, no DDS

#include "gaitdds/sensor_bridge/downlink_gate.hpp"

namespace gaitdds::sensor_bridge {

// What the downlink gate takes from each service's message: the claim
// (status valid), the values to check again, and the checks that failed.
[[nodiscard]] inline PhasePart phase_part(const msg::GaitPhaseEstimate& e) {
  return {e.source_seq(),
          e.status() == msg::ESTIMATE_VALID,
          {e.phase_percent(), e.phase_x(), e.phase_y(), e.slope_deg()},
          e.failed_checks()};
}

[[nodiscard]] inline ModePart mode_part(const msg::ModeEstimate& e) {
  const auto& p = e.probabilities();
  return {e.source_seq(),
          e.status() == msg::ESTIMATE_VALID,
          {static_cast<int>(e.mode()), {p[0], p[1], p[2]}},
          e.failed_checks()};
}

}  // namespace gaitdds::sensor_bridge

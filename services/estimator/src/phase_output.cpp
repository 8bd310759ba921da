#include "gaitdds/estimator/phase_output.hpp"

#include <limits>

#include "gaitdds/core/signal/gait_phase.hpp"

namespace gaitdds::estimator {

void PhaseOutput::fill(Message& message, std::span<const float> outputs) {
  if (outputs.size() < 3) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    message.phase_x(nan);
    message.phase_y(nan);
    message.phase_percent(nan);
    message.slope_deg(nan);
    return;
  }
  message.phase_x(outputs[0]);
  message.phase_y(outputs[1]);
  message.phase_percent(core::signal::vector_to_phase({outputs[0], outputs[1]}));
  message.slope_deg(outputs[2]);
}

std::uint16_t PhaseOutput::check(const Message& message, const core::online::EstimateBounds& bounds) {
  return core::online::check_phase_estimate(
      {message.phase_percent(), message.phase_x(), message.phase_y(), message.slope_deg()}, bounds);
}

}  // namespace gaitdds::estimator

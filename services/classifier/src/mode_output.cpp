#include "gaitdds/classifier/mode_output.hpp"

#include <algorithm>
#include <limits>

namespace gaitdds::classifier {

void ModeOutput::fill(Message& message, std::span<const float> outputs) {
  if (outputs.size() < 3) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    message.probabilities({nan, nan, nan});
    message.mode(msg::LEVEL_WALKING);
    return;
  }
  message.probabilities({outputs[0], outputs[1], outputs[2]});
  const auto best = std::max_element(outputs.begin(), outputs.begin() + 3) - outputs.begin();
  message.mode(static_cast<msg::LocomotionMode>(best));
}

std::uint16_t ModeOutput::check(const Message& message, const core::online::EstimateBounds& bounds) {
  const auto& p = message.probabilities();
  return core::online::check_mode_estimate({static_cast<int>(message.mode()), {p[0], p[1], p[2]}}, bounds);
}

}  // namespace gaitdds::classifier

#include "gaitdds/core/signal/gait_phase.hpp"

#include <cmath>
#include <numbers>

namespace gaitdds::core::signal {

namespace {
constexpr double kRadiansPerPercent = 2.0 * std::numbers::pi / 100.0;
}

PhaseVector phase_to_vector(double phase_percent) {
  const double angle = phase_percent * kRadiansPerPercent;
  return PhaseVector{std::cos(angle), std::sin(angle)};
}

double wrap_phase_percent(double phase_percent) {
  double wrapped = std::fmod(phase_percent, 100.0);
  if (wrapped < 0.0) {
    wrapped += 100.0;
  }
  // fmod of a tiny negative number plus 100 can round to exactly 100.
  return wrapped >= 100.0 ? 0.0 : wrapped;
}

double vector_to_phase(const PhaseVector& v) { return wrap_phase_percent(std::atan2(v.y, v.x) / kRadiansPerPercent); }

double circular_phase_error(double phase_a_percent, double phase_b_percent) {
  const double difference = wrap_phase_percent(phase_a_percent - phase_b_percent);
  return difference > 50.0 ? 100.0 - difference : difference;
}

}  // namespace gaitdds::core::signal

#pragma once

#include "gaitdds/core/paper_constants.hpp"

namespace gaitdds::core::signal {

// Gait phase in % of the stride: 0 at touchdown, 100 at the next touchdown of
// the same foot. Liftoff is fixed at 63 % (paper II.C.3).
inline constexpr double kLiftoffPhasePercent = paper::kLiftoffPhasePercent;

// The paper's continuous representation (II.C.4) with r = 1:
// x = cos(2π g / 100), y = sin(2π g / 100).
struct PhaseVector {
  double x = 1.0;
  double y = 0.0;
};

[[nodiscard]] PhaseVector phase_to_vector(double phase_percent);
// atan2(y, x) mapped onto [0, 100). The radius does not matter; (0, 0) maps to 0.
[[nodiscard]] double vector_to_phase(const PhaseVector& v);
// Wraps any finite phase onto [0, 100).
[[nodiscard]] double wrap_phase_percent(double phase_percent);
// Shortest distance on the phase circle, in [0, 50]: 99 % vs 1 % is 2 %.
[[nodiscard]] double circular_phase_error(double phase_a_percent, double phase_b_percent);

}  // namespace gaitdds::core::signal

#pragma once

#include <cstddef>
#include <utility>
#include <vector>
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::sim {

// A value and its first two derivatives with respect to the curve parameter.
struct CurvePoint {
  double value = 0.0;
  double first = 0.0;
  double second = 0.0;
};

// A 1-periodic curve, a0 + Σ_k (a_k cos 2πku + b_k sin 2πku), least-squares
// fitted to control points. Smooth everywhere, with exact derivatives, which
// the simulator needs to derive accelerations from positions analytically.
class PeriodicCurve {
 public:
  // control_points: (u in [0, 1), value); needs more than 2·harmonics points.
  PeriodicCurve(const std::vector<std::pair<double, double>>& control_points, std::size_t harmonics);

  [[nodiscard]] CurvePoint at(double u) const;

 private:
  std::vector<double> cos_coefficients_;  // [0] is a0
  std::vector<double> sin_coefficients_;  // [0] unused
};

// Minimum-jerk step from 0 (tau ≤ 0) to 1 (tau ≥ 1): 10τ³ − 15τ⁴ + 6τ⁵, with
// zero velocity and acceleration at both ends, so chained pieces stay C².
[[nodiscard]] CurvePoint minimum_jerk_step(double tau);

// A bump from 0 up to 1 at τ = 0.5 and back to 0: 64 τ³ (1 − τ)³, zero outside
// [0, 1]; zero value, velocity and acceleration at both ends.
[[nodiscard]] CurvePoint smooth_bump(double tau);

// The quintic on τ in [0, 1] that starts with value, first and second
// derivative `start` and ends with `end` (derivatives with respect to τ).
[[nodiscard]] CurvePoint quintic_hermite(double tau, const CurvePoint& start, const CurvePoint& end);

}  // namespace gaitdds::offline::sim

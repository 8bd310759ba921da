#include "gaitdds/offline/sim/smooth_curves.hpp"

#include <algorithm>
#include <array>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gaitdds::offline::sim {

PeriodicCurve::PeriodicCurve(const std::vector<std::pair<double, double>>& control_points, std::size_t harmonics) {
  const std::size_t columns = 1 + 2 * harmonics;
  if (control_points.size() < columns) {
    throw std::invalid_argument("periodic curve: " + std::to_string(control_points.size()) +
                                " control points cannot determine " + std::to_string(harmonics) + " harmonics");
  }
  Eigen::MatrixXd basis(static_cast<Eigen::Index>(control_points.size()), static_cast<Eigen::Index>(columns));
  Eigen::VectorXd values(static_cast<Eigen::Index>(control_points.size()));
  for (std::size_t i = 0; i < control_points.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    const double u = control_points[i].first;
    basis(row, 0) = 1.0;
    for (std::size_t k = 1; k <= harmonics; ++k) {
      const double angle = 2.0 * std::numbers::pi * static_cast<double>(k) * u;
      basis(row, static_cast<Eigen::Index>(2 * k - 1)) = std::cos(angle);
      basis(row, static_cast<Eigen::Index>(2 * k)) = std::sin(angle);
    }
    values(row) = control_points[i].second;
  }
  const Eigen::VectorXd coefficients = basis.colPivHouseholderQr().solve(values);
  cos_coefficients_.assign(harmonics + 1, 0.0);
  sin_coefficients_.assign(harmonics + 1, 0.0);
  cos_coefficients_[0] = coefficients(0);
  for (std::size_t k = 1; k <= harmonics; ++k) {
    cos_coefficients_[k] = coefficients(static_cast<Eigen::Index>(2 * k - 1));
    sin_coefficients_[k] = coefficients(static_cast<Eigen::Index>(2 * k));
  }
}

CurvePoint PeriodicCurve::at(double u) const {
  CurvePoint p{cos_coefficients_[0], 0.0, 0.0};
  for (std::size_t k = 1; k < cos_coefficients_.size(); ++k) {
    const double w = 2.0 * std::numbers::pi * static_cast<double>(k);
    const double c = std::cos(w * u);
    const double s = std::sin(w * u);
    const double a = cos_coefficients_[k];
    const double b = sin_coefficients_[k];
    p.value += a * c + b * s;
    p.first += w * (-a * s + b * c);
    p.second += -w * w * (a * c + b * s);
  }
  return p;
}

CurvePoint minimum_jerk_step(double tau) {
  if (tau <= 0.0) {
    return {0.0, 0.0, 0.0};
  }
  if (tau >= 1.0) {
    return {1.0, 0.0, 0.0};
  }
  const double t2 = tau * tau;
  const double t3 = t2 * tau;
  return {t3 * (10.0 - 15.0 * tau + 6.0 * t2), 30.0 * t2 * (1.0 - tau) * (1.0 - tau),
          60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau)};
}

CurvePoint smooth_bump(double tau) {
  if (tau <= 0.0 || tau >= 1.0) {
    return {0.0, 0.0, 0.0};
  }
  // f = 64 g³ with g = τ(1 − τ): f' = 192 g² g', f'' = 384 g g'² + 192 g² g''
  const double g = tau * (1.0 - tau);
  const double dg = 1.0 - 2.0 * tau;
  return {64.0 * g * g * g, 192.0 * g * g * dg, 384.0 * g * dg * dg - 384.0 * g * g};
}

CurvePoint quintic_hermite(double tau, const CurvePoint& start, const CurvePoint& end) {
  const double t = std::clamp(tau, 0.0, 1.0);
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double t4 = t3 * t;
  const double t5 = t4 * t;
  // Basis functions (value, d/dτ, d²/dτ²) for start value, slope, curvature, then the same at the end.
  const std::array<CurvePoint, 6> basis{{
      {1 - 10 * t3 + 15 * t4 - 6 * t5, -30 * t2 + 60 * t3 - 30 * t4, -60 * t + 180 * t2 - 120 * t3},
      {t - 6 * t3 + 8 * t4 - 3 * t5, 1 - 18 * t2 + 32 * t3 - 15 * t4, -36 * t + 96 * t2 - 60 * t3},
      {0.5 * t2 - 1.5 * t3 + 1.5 * t4 - 0.5 * t5, t - 4.5 * t2 + 6 * t3 - 2.5 * t4, 1 - 9 * t + 18 * t2 - 10 * t3},
      {10 * t3 - 15 * t4 + 6 * t5, 30 * t2 - 60 * t3 + 30 * t4, 60 * t - 180 * t2 + 120 * t3},
      {-4 * t3 + 7 * t4 - 3 * t5, -12 * t2 + 28 * t3 - 15 * t4, -24 * t + 84 * t2 - 60 * t3},
      {0.5 * t3 - t4 + 0.5 * t5, 1.5 * t2 - 4 * t3 + 2.5 * t4, 3 * t - 12 * t2 + 10 * t3},
  }};
  const std::array<double, 6> weights{start.value, start.first, start.second, end.value, end.first, end.second};
  CurvePoint p;
  for (std::size_t i = 0; i < basis.size(); ++i) {
    p.value += weights[i] * basis[i].value;
    p.first += weights[i] * basis[i].first;
    p.second += weights[i] * basis[i].second;
  }
  return p;
}

}  // namespace gaitdds::offline::sim

#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "gaitdds/core/nn/mlp.hpp"
#include "gaitdds/core/signal/gait_phase.hpp"

namespace gaitdds::test {

// How far estimates that came through the services are from the offline
// batch pipeline on the same samples (float32 GEMV vs GEMM: ~1e-5 at most).
class BatchComparison {
 public:
  // phase_slope and probabilities: batch outputs, columns e and m for this
  // sample (the networks' windows may differ in length).
  void add(double phase_percent, double slope_deg, int mode, const std::array<double, 3>& p,
           const core::nn::MatrixX<float>& phase_slope, Eigen::Index e, const core::nn::MatrixX<float>& probabilities,
           Eigen::Index m) {
    const double batch_phase = core::signal::vector_to_phase({phase_slope(0, e), phase_slope(1, e)});
    max_phase_error_ =
        std::max(max_phase_error_, std::abs(core::signal::circular_phase_error(phase_percent, batch_phase)));
    max_slope_error_ = std::max(max_slope_error_, std::abs(slope_deg - phase_slope(2, e)));
    Eigen::Index best = 0;
    for (Eigen::Index k = 0; k < 3; ++k) {
      max_probability_error_ =
          std::max(max_probability_error_, std::abs(p[static_cast<std::size_t>(k)] - probabilities(k, m)));
      best = probabilities(k, m) > probabilities(best, m) ? k : best;
    }
    mode_mismatch_ += mode == static_cast<int>(best) ? 0U : 1U;
  }

  [[nodiscard]] bool equal() const {
    return max_phase_error_ < 1e-3 && max_slope_error_ < 1e-3 && max_probability_error_ < 1e-4 && mode_mismatch_ == 0;
  }

  [[nodiscard]] std::string describe() const {
    char text[200];
    std::snprintf(text, sizeof text,
                  "max |phase error| %.2e %%, max |slope error| %.2e°, max |probability error| %.2e, %zu mode "
                  "mismatches",
                  max_phase_error_, max_slope_error_, max_probability_error_, mode_mismatch_);
    return text;
  }

 private:
  double max_phase_error_ = 0.0;
  double max_slope_error_ = 0.0;
  double max_probability_error_ = 0.0;
  std::size_t mode_mismatch_ = 0;
};

}  // namespace gaitdds::test

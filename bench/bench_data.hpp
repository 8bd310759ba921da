#pragma once

// Inputs shared by the benchmarks: speed does not depend on the values, but
// they should be of realistic magnitude.
#include <random>
#include <vector>

#include "gaitdds/core/signal/normalization.hpp"
#include "gaitdds/core/signal/sagittal_sample.hpp"

namespace gaitdds::bench {

inline std::vector<core::signal::SagittalSample> random_signal(std::size_t count) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<core::signal::SagittalSample> samples(count);
  for (auto& s : samples) {
    s = {9.81 + noise(rng), noise(rng), noise(rng)};
  }
  return samples;
}

inline core::signal::NormalizationStats typical_stats() {
  core::signal::NormalizationStats stats;
  stats.mean = {9.81, 0.0, 0.0, 9.81, 0.0, 0.0};
  stats.std = {3.0, 2.0, 2.5, 0.5, 0.4, 0.3};
  return stats;
}

}  // namespace gaitdds::bench

#pragma once

#include <cstdint>
#include <vector>

#include "gaitdds/core/signal/sagittal_sample.hpp"

namespace gaitdds::demo {

// A deterministic gait-like shank signal for the demo: a few harmonics of the
// stride frequency plus sensor noise. It is not a biomechanical model (that is
// gait-sim's job); it only gives the preprocessing something walk-shaped.
struct SyntheticWalk {
  double stride_s = 1.1;
  double sample_rate_hz = 200.0;
  std::uint64_t seed = 1;

  [[nodiscard]] std::vector<core::SagittalSample> generate(double duration_s) const;
};

}  // namespace gaitdds::demo

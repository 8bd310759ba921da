#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "gaitdds/core/io/recording.hpp"
#include "gaitdds/core/signal/sagittal_sample.hpp"

namespace gaitdds::tools {

// A deterministic gait-like shank signal: a few harmonics of the stride
// frequency, shaped differently per mode, plus sensor noise, with exact labels
// (phase 0 % → 63 % at 60 % of the stride → 100 %; slope 0 / +30° / −30°).
// It is NOT a biomechanical model (that is gait-sim's job, issue #4): it only
// gives the demo, the tool tests and the benchmarks something walk-shaped and
// learnable to work on.
struct SyntheticWalk {
  double stride_s = 1.1;
  double sample_rate_hz = 200.0;
  std::uint64_t seed = 1;

  [[nodiscard]] std::vector<core::SagittalSample> generate(double duration_s) const;
  // Consecutive segments of (mode, duration in s); NW segments stand still.
  [[nodiscard]] core::io::Recording labelled_recording(
      const std::vector<std::pair<core::io::ModeLabel, double>>& segments) const;
};

}  // namespace gaitdds::tools

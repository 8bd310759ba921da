#pragma once

#include <span>
#include <vector>
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::import {

// Band-limited resampling of a uniformly sampled signal with a Lanczos
// (windowed-sinc) kernel of `lobes` lobes: sample k of the result is the
// signal at t = k / rate_out_hz, for every t within the input. Up-sampling
// interpolates through the input samples exactly; down-sampling widens the
// kernel so it low-passes at the new Nyquist frequency (no aliasing).
// Weights are normalised, so a constant stays exactly constant; at the ends
// the first/last sample is repeated. An output sample whose kernel reaches a
// NaN is NaN, so a gap stays a gap (and grows by the kernel's half-width).
// Eight lobes: Lanczos converges slowly in the passband — a 2.5 Hz sine
// taken from 56.35 to 200 Hz is off by 4.9e-3 with 3 lobes, 2.2e-3 with 5
// and 6.9e-4 with 8 (linear interpolation: 9.7e-3).
// Used to bring HuGaDB (56.35 Hz) to the pipeline's 200 Hz
// (docs/preprocessing.md#resampling). Throws std::invalid_argument on rates ≤ 0.
[[nodiscard]] std::vector<double> resample_lanczos(std::span<const double> input, double rate_in_hz, double rate_out_hz,
                                                   int lobes = 8);

}  // namespace gaitdds::offline::import

#pragma once

#include <cstddef>

// The numbers of the method (Weigand et al., section II), in one place. Code
// that needs one of them names it from here; a model file records the values
// it was trained with, so these are defaults, not the only allowed values.
namespace gaitdds::core::paper {

inline constexpr double kSampleRateHz = 200.0;             // fs; Ts = 5 ms
inline constexpr double kLowpassCutoffHz = 12.0;           // 2nd-order Butterworth, causal
inline constexpr double kAngleTimeConstantS = 1.0;         // pseudo-integration of the angular rate
inline constexpr double kVelocityTimeConstantS = 1.0 / 3;  // pseudo-integration of the accelerations
inline constexpr std::size_t kWindowLengthSamples = 60;    // 300 ms at 200 Hz
inline constexpr double kLiftoffPhasePercent = 63.0;       // gait phase at liftoff
// Evaluation excludes this many samples (1.29 s at 200 Hz) before and after
// every labelled mode change; online calibration waits as long after one.
inline constexpr std::size_t kTransitionMarginSamples = 258;

}  // namespace gaitdds::core::paper

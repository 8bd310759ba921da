#pragma once

// A recording as another sensor, or the same sensor mounted otherwise, would
// have recorded the same walk: turned on the shank, or sampling slower; or
// the same walk at another cadence. Used to score models under such changes
// and to train on them.
#include <cstddef>

#include "gaitdds/offline/formats/recording.hpp"

namespace gaitdds::offline::import {

// Shank-frame axes, in the order of signal::Vec3: anterior, proximal, right.
inline constexpr std::size_t kShankAxes = 3;
[[nodiscard]] const char* shank_axis_name(std::size_t axis);

// The sensor turned by `degrees` about one shank axis, right-handed (both the
// accelerometer and the gyroscope); labels and times unchanged.
void turn_sensor(formats::Recording& recording, std::size_t axis, double degrees);

// The IMU sampled at `source_rate_hz` (band-limited to it), then brought back
// to the recording's rate as the importer does. Samples the resampling cannot
// give (at the end) are NaN: gaps, as a dropped sample would be.
void sample_sensor_at(formats::Recording& recording, double source_rate_hz);

// The walk at another cadence: every signal stretched in time to
// `duration_factor` times its length (above 1: slower), band-limited and at
// the recording's rate; the angular rates divided by the factor, so every
// angle the shank swings through stays. The accelerometer is not scaled:
// gravity, which dominates it, does not change with cadence, and which part
// is the limb's own acceleration (that would scale by 1/factor²) is not known
// without the shank's orientation. Phase is interpolated around the circle,
// slope, mode and button presses taken from the nearest sample. Throws
// std::invalid_argument unless 0.5 <= duration_factor <= 2.
void stretch_time(formats::Recording& recording, double duration_factor);

}  // namespace gaitdds::offline::import

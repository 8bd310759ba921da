#pragma once

// A recording as another sensor, or the same sensor mounted otherwise, would
// have recorded the same walk: turned on the shank, or sampling slower. Used
// to score models under such changes and to train on them.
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

}  // namespace gaitdds::offline::import

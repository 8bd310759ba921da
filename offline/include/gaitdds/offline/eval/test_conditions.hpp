#pragma once

// Conditions applied to test recordings to measure how robust models are to
// hardware, placement and walking they were not trained on: the sensor turned
// on the shank, a sensor that sampled slower than the pipeline, a person who
// walks at another cadence.
#include <optional>
#include <string>

#include "gaitdds/offline/formats/recording.hpp"

namespace gaitdds::offline::eval {

struct TestConditions {
  // The sensor turned by `rotation_deg` about one axis of the shank frame
  // (0 anterior, 1 proximal, 2 right), right-handed, without the services'
  // mounting correction knowing of it.
  std::optional<std::size_t> rotation_axis;
  double rotation_deg = 0.0;
  // The IMU sampled at this rate (band-limited to it), then brought back to
  // the recording's rate as the importer does.
  std::optional<double> source_rate_hz;
  // The walk stretched in time by this factor (import::stretch_time; above 1:
  // slower), before the sensor's sampling.
  std::optional<double> duration_factor;

  [[nodiscard]] bool any() const {
    return rotation_axis.has_value() || source_rate_hz.has_value() || duration_factor.has_value();
  }
  // e.g. "turned 10° about proximal, stretched in time x1.15, sampled at 40 Hz"
  [[nodiscard]] std::string describe() const;
};

// "anterior:10", "proximal:-15", "right:5" → the rotation of `conditions`;
// false for anything else.
[[nodiscard]] bool parse_rotation(const std::string& text, TestConditions& conditions);

// The recording as the sensor under those conditions would have recorded it;
// labels and times unchanged but for a stretch, which stretches them too.
// Samples the resampling cannot give (at the end) are NaN: gaps, as a dropped
// sample would be.
[[nodiscard]] formats::Recording apply_test_conditions(const TestConditions& conditions, formats::Recording recording);

}  // namespace gaitdds::offline::eval

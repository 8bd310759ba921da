#pragma once

#include "gaitdds/core/io/calibration_file.hpp"

namespace gaitdds::test {

// A plausible normalisation of one device (a shank at rest reads 9.81 m/s²
// along its long axis), as an online calibration would store it.
inline core::io::DeviceCalibration plausible_device_calibration() {
  core::io::DeviceCalibration c;
  c.stats.mean = {9.81, 0.0, 0.0, 9.81, 0.0, 0.0};
  c.stats.std = {3.0, 2.0, 2.5, 0.5, 0.4, 0.3};
  c.stats.samples_used = 1000;
  c.source = "online";
  return c;
}

}  // namespace gaitdds::test

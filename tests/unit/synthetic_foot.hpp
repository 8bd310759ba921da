#pragma once

#include <cmath>
#include <numbers>

namespace gaitdds::test {

// A foot's sagittal rate over strides of 1.1 s: at rest in stance, a push-off
// dip to −10 rad/s ending at liftoff, a swing arch of +6 rad/s, and a fall
// through zero to −4 rad/s at the heel strike 0.4 s after liftoff.
inline double foot_rate(double t, double first_liftoff_s) {
  const double u = std::fmod(t - first_liftoff_s + 11.0, 1.1);  // time since the last liftoff
  if (u >= 1.0) {  // push-off: cosine dip from 0 down to −10 and back up to 0 at liftoff (u = 1.1)
    return -5.0 * (1.0 - std::cos(2.0 * std::numbers::pi * (u - 1.0) / 0.1));
  }
  if (u < 0.4) {  // swing: rises from 0 to +6 and falls to −4 at heel strike (u = 0.4)
    return u < 0.3 ? 6.0 * std::sin(std::numbers::pi * u / 0.6) : 6.0 - 10.0 * (u - 0.3) / 0.1;
  }
  if (u < 0.45) {  // heel strike impact settling back to rest
    return -4.0 * (0.45 - u) / 0.05;
  }
  return 0.0;
}

}  // namespace gaitdds::test

#include "gaitdds/offline/import/sensor_changes.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "gaitdds/offline/import/resample.hpp"

namespace gaitdds::offline::import {

namespace {

signal::Vec3 turned(const signal::Vec3& v, std::size_t axis, double c, double s) {
  const std::size_t a = (axis + 1) % 3;  // the two axes in the plane of the turn, right-handed
  const std::size_t b = (axis + 2) % 3;
  signal::Vec3 out = v;
  out[a] = c * v[a] - s * v[b];
  out[b] = s * v[a] + c * v[b];
  return out;
}

// One channel at source_rate_hz and back at the recording's rate, NaN beyond what that gives.
void resample_channel(std::vector<signal::Vec3>& channel, std::size_t k, double rate_hz, double source_rate_hz) {
  std::vector<double> values(channel.size());
  for (std::size_t i = 0; i < channel.size(); ++i) {
    values[i] = channel[i][k];
  }
  const std::vector<double> slow = resample_lanczos(values, rate_hz, source_rate_hz);
  const std::vector<double> back = resample_lanczos(slow, source_rate_hz, rate_hz);
  for (std::size_t i = 0; i < channel.size(); ++i) {
    channel[i][k] = i < back.size() ? back[i] : std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

const char* shank_axis_name(std::size_t axis) {
  static constexpr std::array<const char*, kShankAxes> kNames = {"anterior", "proximal", "right"};
  return kNames.at(axis);
}

void turn_sensor(formats::Recording& r, std::size_t axis, double degrees) {
  const double angle = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  for (std::size_t i = 0; i < r.size(); ++i) {
    r.acc_mps2[i] = turned(r.acc_mps2[i], axis, c, s);
    r.gyro_radps[i] = turned(r.gyro_radps[i], axis, c, s);
  }
}

void sample_sensor_at(formats::Recording& r, double source_rate_hz) {
  for (std::size_t k = 0; k < 3; ++k) {
    resample_channel(r.acc_mps2, k, r.metadata.sample_rate_hz, source_rate_hz);
    resample_channel(r.gyro_radps, k, r.metadata.sample_rate_hz, source_rate_hz);
  }
}

}  // namespace gaitdds::offline::import

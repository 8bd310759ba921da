#include "gaitdds/offline/import/sensor_changes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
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

std::vector<double> component(const std::vector<signal::Vec3>& channel, std::size_t k) {
  std::vector<double> values(channel.size());
  for (std::size_t i = 0; i < channel.size(); ++i) {
    values[i] = channel[i][k];
  }
  return values;
}

// One channel at source_rate_hz and back at the recording's rate, NaN beyond what that gives.
void resample_channel(std::vector<signal::Vec3>& channel, std::size_t k, double rate_hz, double source_rate_hz) {
  const std::vector<double> slow = resample_lanczos(component(channel, k), rate_hz, source_rate_hz);
  const std::vector<double> back = resample_lanczos(slow, source_rate_hz, rate_hz);
  for (std::size_t i = 0; i < channel.size(); ++i) {
    channel[i][k] = i < back.size() ? back[i] : std::numeric_limits<double>::quiet_NaN();
  }
}

// One channel stretched to `factor` times its length at the same rate (more samples when slower).
std::vector<double> stretched(const std::vector<double>& values, double factor) {
  return resample_lanczos(values, 1.0, factor);
}

void stretch_vectors(std::vector<signal::Vec3>& channel, double factor, double gain) {
  std::vector<signal::Vec3> out;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::vector<double> longer = stretched(component(channel, k), factor);
    out.resize(longer.size());
    for (std::size_t i = 0; i < longer.size(); ++i) {
      out[i][k] = gain * longer[i];
    }
  }
  channel = std::move(out);
}

// Phase (%) at a fractional input position: the shorter way round between its two samples.
double phase_between(const std::vector<double>& phase_percent, double position) {
  const auto i = static_cast<std::size_t>(position);
  const double fraction = position - static_cast<double>(i);
  const double a = phase_percent[i];
  if (i + 1 >= phase_percent.size() || fraction == 0.0) {
    return a;
  }
  const double b = phase_percent[i + 1];
  if (std::isnan(a) || std::isnan(b)) {
    return fraction < 0.5 ? a : b;
  }
  const double step = std::remainder(b - a, 100.0);
  return std::fmod(a + fraction * step + 100.0, 100.0);
}

template <typename T>
std::vector<T> nearest_samples(const std::vector<T>& values, double factor, std::size_t count) {
  std::vector<T> out(count);
  for (std::size_t n = 0; n < count; ++n) {
    const auto i = static_cast<std::size_t>(std::lround(static_cast<double>(n) / factor));
    out[n] = values[std::min(i, values.size() - 1)];
  }
  return out;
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

void stretch_time(formats::Recording& r, double factor) {
  if (!(factor >= 0.5 && factor <= 2.0)) {
    throw std::invalid_argument("stretch_time: the duration factor must be 0.5-2");
  }
  if (r.size() < 2) {
    return;
  }
  stretch_vectors(r.acc_mps2, factor, 1.0);
  stretch_vectors(r.gyro_radps, factor, 1.0 / factor);
  const std::size_t count = r.acc_mps2.size();
  for (std::vector<double>* force : {&r.heel_force, &r.ball_force, &r.toe_force}) {
    if (!force->empty()) {
      *force = stretched(*force, factor);
    }
  }
  std::vector<double> phase(count);
  for (std::size_t n = 0; n < count; ++n) {
    phase[n] = phase_between(r.phase_percent, static_cast<double>(n) / factor);
  }
  r.phase_percent = std::move(phase);
  r.slope_deg = nearest_samples(r.slope_deg, factor, count);
  r.mode = nearest_samples(r.mode, factor, count);
  if (!r.button.empty()) {
    std::vector<formats::ModeLabel> presses(count, formats::ModeLabel::Unlabelled);
    for (std::size_t i = 0; i < r.button.size(); ++i) {
      if (r.button[i] != formats::ModeLabel::Unlabelled) {
        presses[std::min(count - 1, static_cast<std::size_t>(std::lround(static_cast<double>(i) * factor)))] =
            r.button[i];
      }
    }
    r.button = std::move(presses);
  }
  const double start_s = r.time_s.front();
  r.time_s.resize(count);
  for (std::size_t n = 0; n < count; ++n) {
    r.time_s[n] = start_s + static_cast<double>(n) / r.metadata.sample_rate_hz;
  }
}

}  // namespace gaitdds::offline::import

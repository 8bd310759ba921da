#include "gaitdds/offline/eval/test_conditions.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "gaitdds/offline/import/resample.hpp"

namespace gaitdds::offline::eval {

namespace {

constexpr std::array<const char*, 3> kAxisNames = {"anterior", "proximal", "right"};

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
  const std::vector<double> slow = import::resample_lanczos(values, rate_hz, source_rate_hz);
  const std::vector<double> back = import::resample_lanczos(slow, source_rate_hz, rate_hz);
  for (std::size_t i = 0; i < channel.size(); ++i) {
    channel[i][k] = i < back.size() ? back[i] : std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

std::string TestConditions::describe() const {
  std::string text;
  if (rotation_axis) {
    char turn[64];
    std::snprintf(turn, sizeof turn, "turned %g° about %s", rotation_deg, kAxisNames[*rotation_axis]);
    text = turn;
  }
  if (source_rate_hz) {
    char rate[48];
    std::snprintf(rate, sizeof rate, "sampled at %g Hz", *source_rate_hz);
    text += (text.empty() ? "" : ", ") + std::string(rate);
  }
  return text.empty() ? "as recorded" : text;
}

bool parse_rotation(const std::string& text, TestConditions& conditions) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    return false;
  }
  const std::string axis = text.substr(0, colon);
  double degrees = 0.0;
  const char* first = text.data() + colon + 1;
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(first, last, degrees);
  if (error != std::errc() || end != last || !std::isfinite(degrees) || std::abs(degrees) > 180.0) {
    return false;
  }
  for (std::size_t k = 0; k < kAxisNames.size(); ++k) {
    if (axis == kAxisNames[k]) {
      conditions.rotation_axis = k;
      conditions.rotation_deg = degrees;
      return true;
    }
  }
  return false;
}

formats::Recording apply_test_conditions(const TestConditions& conditions, formats::Recording r) {
  if (conditions.rotation_axis) {
    const double angle = conditions.rotation_deg * std::numbers::pi / 180.0;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    for (std::size_t i = 0; i < r.size(); ++i) {
      r.acc_mps2[i] = turned(r.acc_mps2[i], *conditions.rotation_axis, c, s);
      r.gyro_radps[i] = turned(r.gyro_radps[i], *conditions.rotation_axis, c, s);
    }
  }
  if (conditions.source_rate_hz) {
    for (std::size_t k = 0; k < 3; ++k) {
      resample_channel(r.acc_mps2, k, r.metadata.sample_rate_hz, *conditions.source_rate_hz);
      resample_channel(r.gyro_radps, k, r.metadata.sample_rate_hz, *conditions.source_rate_hz);
    }
  }
  return r;
}

}  // namespace gaitdds::offline::eval

#include "gaitdds/offline/eval/test_conditions.hpp"

#include <charconv>
#include <cmath>

#include "gaitdds/offline/import/sensor_changes.hpp"

namespace gaitdds::offline::eval {

std::string TestConditions::describe() const {
  std::string text;
  if (rotation_axis) {
    char turn[64];
    std::snprintf(turn, sizeof turn, "turned %g° about %s", rotation_deg, import::shank_axis_name(*rotation_axis));
    text = turn;
  }
  if (duration_factor) {
    char stretch[48];
    std::snprintf(stretch, sizeof stretch, "stretched in time x%g", *duration_factor);
    text += (text.empty() ? "" : ", ") + std::string(stretch);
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
  for (std::size_t k = 0; k < import::kShankAxes; ++k) {
    if (axis == import::shank_axis_name(k)) {
      conditions.rotation_axis = k;
      conditions.rotation_deg = degrees;
      return true;
    }
  }
  return false;
}

formats::Recording apply_test_conditions(const TestConditions& conditions, formats::Recording r) {
  if (conditions.rotation_axis) {
    import::turn_sensor(r, *conditions.rotation_axis, conditions.rotation_deg);
  }
  if (conditions.duration_factor) {
    import::stretch_time(r, *conditions.duration_factor);
  }
  if (conditions.source_rate_hz) {
    import::sample_sensor_at(r, *conditions.source_rate_hz);
  }
  return r;
}

}  // namespace gaitdds::offline::eval

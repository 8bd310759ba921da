#include "gaitdds/core/online/estimate_checks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "gaitdds/core/signal/gait_phase.hpp"

namespace gaitdds::core::online {
namespace {

// The phase the vector stands for may differ from the one sent by float
// rounding only.
constexpr double kPhaseAgreementPercent = 0.01;

double circular_distance_percent(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 100.0);
  return std::min(d, 100.0 - d);
}

}  // namespace

void EstimateBounds::validate() const {
  if (!(phase_vector_norm_min > 0.0 && phase_vector_norm_min < 1.0)) {
    throw std::invalid_argument("phase_vector_norm_min: must be in (0, 1)");
  }
  if (!(phase_vector_norm_max > 1.0 && phase_vector_norm_max <= 3.0)) {
    throw std::invalid_argument("phase_vector_norm_max: must be in (1, 3]");
  }
  if (!(slope_limit_deg > 0.0 && slope_limit_deg <= 60.0)) {
    throw std::invalid_argument("slope_limit_deg: must be in (0, 60]");
  }
  if (!(probability_sum_tolerance > 0.0 && probability_sum_tolerance <= 0.01)) {
    throw std::invalid_argument("probability_sum_tolerance: must be in (0, 0.01]");
  }
  if (!(min_top_probability > 1.0 / 3.0 && min_top_probability < 1.0)) {
    throw std::invalid_argument("min_top_probability: must be in (1/3, 1)");
  }
  if (!(disagreement_slope_deg >= 0.0 && disagreement_slope_deg <= 30.0)) {
    throw std::invalid_argument("disagreement_slope_deg: must be in [0, 30]");
  }
  if (!(level_walking_max_slope_deg > 0.0 && level_walking_max_slope_deg <= 30.0)) {
    throw std::invalid_argument("level_walking_max_slope_deg: must be in (0, 30]");
  }
}

std::string describe_failed_checks(std::uint16_t failed) {
  static constexpr std::pair<std::uint16_t, const char*> kNames[] = {
      {estimate_check::kNotFinite, "not finite"},
      {estimate_check::kPhaseOutOfRange, "phase out of range"},
      {estimate_check::kSlopeOutOfRange, "slope out of range"},
      {estimate_check::kModeOutOfRange, "mode or probabilities out of range"},
      {estimate_check::kLowConfidence, "low confidence"},
      {estimate_check::kModeSlopeDisagree, "mode and slope disagree"}};
  std::string text;
  for (const auto& [bit, name] : kNames) {
    if ((failed & bit) != 0) {
      text += (text.empty() ? "" : ", ") + std::string(name);
    }
  }
  return text;
}

std::uint16_t check_phase_estimate(const PhaseEstimateValues& v, const EstimateBounds& bounds) {
  if (!std::isfinite(v.phase_percent) || !std::isfinite(v.phase_x) || !std::isfinite(v.phase_y) ||
      !std::isfinite(v.slope_deg)) {
    return estimate_check::kNotFinite;
  }
  std::uint16_t failed = 0;
  const double norm = std::hypot(v.phase_x, v.phase_y);
  if (!(v.phase_percent >= 0.0 && v.phase_percent < 100.0) ||
      (norm > 0.0 && circular_distance_percent(signal::vector_to_phase({v.phase_x, v.phase_y}), v.phase_percent) >
                         kPhaseAgreementPercent)) {
    failed |= estimate_check::kPhaseOutOfRange;
  }
  if (!(norm >= bounds.phase_vector_norm_min && norm <= bounds.phase_vector_norm_max)) {
    failed |= estimate_check::kLowConfidence;
  }
  if (!(std::abs(v.slope_deg) <= bounds.slope_limit_deg)) {
    failed |= estimate_check::kSlopeOutOfRange;
  }
  return failed;
}

std::uint16_t check_mode_estimate(const ModeEstimateValues& v, const EstimateBounds& bounds) {
  if (!std::all_of(v.probabilities.begin(), v.probabilities.end(), [](double p) { return std::isfinite(p); })) {
    return estimate_check::kNotFinite;
  }
  const bool each_in_unit_range =
      std::all_of(v.probabilities.begin(), v.probabilities.end(), [](double p) { return p >= 0.0 && p <= 1.0; });
  const double sum = v.probabilities[0] + v.probabilities[1] + v.probabilities[2];
  const auto top = std::max_element(v.probabilities.begin(), v.probabilities.end());
  if (v.mode < 0 || v.mode > 2 || !each_in_unit_range || std::abs(sum - 1.0) > bounds.probability_sum_tolerance ||
      v.probabilities[static_cast<std::size_t>(std::clamp(v.mode, 0, 2))] != *top) {
    return estimate_check::kModeOutOfRange;
  }
  return *top >= bounds.min_top_probability ? 0 : estimate_check::kLowConfidence;
}

ModeSlopeDisagreement mode_slope_disagreement(int mode, double slope_deg, const EstimateBounds& bounds) {
  constexpr int kLevel = 0, kAscent = 1, kDescent = 2;
  if (mode == kAscent && slope_deg < -bounds.disagreement_slope_deg) {
    return ModeSlopeDisagreement::kAscentWithDownSlope;
  }
  if (mode == kDescent && slope_deg > bounds.disagreement_slope_deg) {
    return ModeSlopeDisagreement::kDescentWithUpSlope;
  }
  if (mode == kLevel && std::abs(slope_deg) > bounds.level_walking_max_slope_deg) {
    return ModeSlopeDisagreement::kLevelWithSlope;
  }
  return ModeSlopeDisagreement::kNone;
}

}  // namespace gaitdds::core::online

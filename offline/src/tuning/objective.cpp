#include "gaitdds/offline/tuning/objective.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace gaitdds::offline::tuning {

namespace {
constexpr std::array<std::pair<Objective, std::string_view>, 4> kNames = {{
    {Objective::BalancedAccuracy, "balanced-accuracy"},
    {Objective::Accuracy, "accuracy"},
    {Objective::PhaseMae, "phase-mae"},
    {Objective::SlopeSign, "slope-sign"},
}};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::optional<Objective> parse_objective(std::string_view name) {
  for (const auto& [objective, known] : kNames) {
    if (known == name) {
      return objective;
    }
  }
  return std::nullopt;
}

std::string_view to_string(Objective objective) {
  for (const auto& [value, name] : kNames) {
    if (value == objective) {
      return name;
    }
  }
  return "unknown";
}

FoldTotals FoldTotals::of(const eval::Scores& steady) {
  FoldTotals t;
  t.confusion = steady.confusion;
  t.phase_samples = steady.phase_samples;
  t.phase_abs_error_sum_percent = steady.phase_mae_percent * static_cast<double>(steady.phase_samples);
  t.slope_sign_samples = steady.slope_sign_samples;
  t.slope_sign_correct = static_cast<std::size_t>(
      std::llround(steady.slope_sign_accuracy * static_cast<double>(steady.slope_sign_samples)));
  return t;
}

void FoldTotals::merge(const FoldTotals& other) {
  for (std::size_t truth = 0; truth < 3; ++truth) {
    for (std::size_t predicted = 0; predicted < 3; ++predicted) {
      confusion[truth][predicted] += other.confusion[truth][predicted];
    }
  }
  phase_samples += other.phase_samples;
  phase_abs_error_sum_percent += other.phase_abs_error_sum_percent;
  slope_sign_samples += other.slope_sign_samples;
  slope_sign_correct += other.slope_sign_correct;
}

double FoldTotals::value(Objective objective) const {
  switch (objective) {
    case Objective::PhaseMae:
      return phase_samples == 0 ? kNaN : phase_abs_error_sum_percent / static_cast<double>(phase_samples);
    case Objective::SlopeSign:
      return slope_sign_samples == 0
                 ? kNaN
                 : 100.0 * static_cast<double>(slope_sign_correct) / static_cast<double>(slope_sign_samples);
    case Objective::Accuracy:
    case Objective::BalancedAccuracy:
      break;
  }
  std::size_t correct = 0, total = 0, modes_present = 0;
  double recall_sum = 0.0;
  for (std::size_t truth = 0; truth < 3; ++truth) {
    std::size_t row = 0;
    for (const std::size_t n : confusion[truth]) {
      row += n;
    }
    correct += confusion[truth][truth];
    total += row;
    if (row > 0) {
      ++modes_present;
      recall_sum += static_cast<double>(confusion[truth][truth]) / static_cast<double>(row);
    }
  }
  if (total == 0) {
    return kNaN;
  }
  return objective == Objective::Accuracy ? 100.0 * static_cast<double>(correct) / static_cast<double>(total)
                                          : 100.0 * recall_sum / static_cast<double>(modes_present);
}

double loss_of(Objective objective, double value) {
  if (std::isnan(value)) {
    return HUGE_VAL;
  }
  return objective == Objective::PhaseMae ? value : -value;
}

double phase_mae_rise_points(const FoldTotals& trial, const FoldTotals& base) {
  return trial.value(Objective::PhaseMae) - base.value(Objective::PhaseMae);
}

double loss_within_phase_bound(Objective objective, const FoldTotals& trial, const FoldTotals& base,
                               double max_rise_points) {
  constexpr double kPastTheBound = 1000.0;
  const double rise_points = phase_mae_rise_points(trial, base);
  if (rise_points > max_rise_points) {
    return kPastTheBound + (rise_points - max_rise_points);
  }
  return loss_of(objective, trial.value(objective));
}

}  // namespace gaitdds::offline::tuning

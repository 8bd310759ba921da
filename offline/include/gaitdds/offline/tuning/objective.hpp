#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "gaitdds/offline/eval/scores.hpp"

namespace gaitdds::offline::tuning {

// What a search optimises, pooled over the scored folds' steady gait.
enum class Objective { BalancedAccuracy, Accuracy, PhaseMae, SlopeSign };

[[nodiscard]] std::optional<Objective> parse_objective(std::string_view name);
[[nodiscard]] std::string_view to_string(Objective objective);

// What pooling needs of one fold's steady scores: the confusion matrix and
// the error sums, so pooled figures weigh each sample once, as gait-crossval's.
struct FoldTotals {
  std::array<std::array<std::size_t, 3>, 3> confusion{};  // [truth][predicted], LW SA SD
  std::size_t phase_samples = 0;
  double phase_abs_error_sum_percent = 0.0;
  std::size_t slope_sign_samples = 0;
  std::size_t slope_sign_correct = 0;

  [[nodiscard]] static FoldTotals of(const eval::Scores& steady);
  void merge(const FoldTotals& other);
  // The objective in percent; NaN when the folds hold none of its samples.
  [[nodiscard]] double value(Objective objective) const;

  friend bool operator==(const FoldTotals&, const FoldTotals&) = default;
};

// Lower is better: the phase error as it is, the accuracies negated; NaN
// (no samples of the objective) worst of all.
[[nodiscard]] double loss_of(Objective objective, double value);

// How many points the trial's pooled phase MAE lies above the base's.
[[nodiscard]] double phase_mae_rise_points(const FoldTotals& trial, const FoldTotals& base);

// The loss of a search that may spend at most max_rise_points of pooled
// phase MAE over the base configuration's, on the same folds, for its
// objective: within the bound the objective's loss, past it a loss worse
// than any within it (those lie within ±100) that grows with the excess, so
// the proposals are drawn back towards the bound.
[[nodiscard]] double loss_within_phase_bound(Objective objective, const FoldTotals& trial, const FoldTotals& base,
                                             double max_rise_points);

}  // namespace gaitdds::offline::tuning

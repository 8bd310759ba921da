#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/signal/normalization.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/formats/recording.hpp"

// The classifier's mode decided together with the estimator's slope
// (docs/training.md#cross-validation): the two networks see the same
// shank, and a slope of −25° is evidence for stair descent whatever the
// classifier answers. Bayes' rule combines them, with how the estimator's
// slope is spread in each true mode measured on people it never trained on.
namespace gaitdds::offline::eval {

// What both networks answered for one sample of a recording.
struct ModeSlopeAnswer {
  formats::ModeLabel label;
  bool near_mode_change;
  bool follows_previous;               // the sample right after the previous answer's
  std::array<float, 3> probabilities;  // the classifier's P(LW), P(SA), P(SD), averaged and smoothed
  float slope_deg;                     // the estimator's slope
};

// Every sample of the recording that both the classifier members and the
// estimator members answered, in order, each network run as
// predict_labelled runs it (its own normalisation stats).
[[nodiscard]] std::vector<ModeSlopeAnswer> answer_mode_and_slope(
    std::span<const model::Model> classifiers, const signal::NormalizationStats& classifier_stats,
    std::span<const model::Model> estimators, const signal::NormalizationStats& estimator_stats,
    const formats::Recording& recording, std::size_t margin_samples, std::size_t mode_smoothing_samples);

// How the estimator's slope is distributed in each true gait mode: a
// histogram with one bin per degree over ±kRangeDeg (steeper answers fall
// in the end bins), each bin counted once more than observed so that no
// slope is impossible in any mode. A slope that is not a number is no
// evidence: it is not counted and is as likely in every mode.
class SlopeLikelihood {
 public:
  static constexpr int kRangeDeg = 60;

  void add(formats::ModeLabel truth, float slope_deg);  // anything but LW, SA, SD, or a NaN slope, is ignored
  void merge(const SlopeLikelihood& other);
  [[nodiscard]] double log_likelihood(std::size_t mode, float slope_deg) const;  // mode 0 LW, 1 SA, 2 SD
  [[nodiscard]] std::size_t samples(std::size_t mode) const { return totals_[mode]; }

 private:
  static constexpr std::size_t kBins = 2 * kRangeDeg + 1;
  static std::size_t bin(float slope_deg);
  std::array<std::array<std::size_t, kBins>, 3> counts_{};
  std::array<std::size_t, 3> totals_{};
};

// The likelihood of the steady answers' slopes given their labelled modes.
[[nodiscard]] SlopeLikelihood steady_slope_likelihood(std::span<const ModeSlopeAnswer> answers);

// argmax over the modes of log P_classifier(mode) + log p(slope | mode):
// Bayes' rule with the slope taken as independent evidence given the mode.
[[nodiscard]] std::size_t fused_mode(const ModeSlopeAnswer& answer, const SlopeLikelihood& likelihood);

// The answers' mode accuracy with the modes decided by fused_mode.
[[nodiscard]] ModelScores score_fused_modes(std::span<const ModeSlopeAnswer> answers, const SlopeLikelihood& likelihood,
                                            double sample_period_ms);

// Leave-one-subject-out: each subject's answers decided with the likelihood
// of every other subject's steady answers (each from its own fold's
// estimator), so no subject's labels decide its own modes.
[[nodiscard]] std::vector<ModelScores> score_fused_modes_by_subject(
    const std::vector<std::vector<ModeSlopeAnswer>>& answers_by_subject, double sample_period_ms);

}  // namespace gaitdds::offline::eval

#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/nn/mlp.hpp"
#include "gaitdds/core/online/estimate_checks.hpp"
#include "gaitdds/core/signal/normalization.hpp"
#include "gaitdds/offline/eval/scores.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::eval {

// How often the plausibility checks (docs/safety.md) would refuse a model
// pair's answers on labelled walking: the figures the default bounds are
// chosen by.
struct CheckCounts {
  std::size_t answers = 0;      // samples in a gait mode with both windows ready
  std::size_t refused = 0;      // answers failing at least one check
  online::ReasonCounts by_bit;  // answers per failed check bit
  // Per answer, what the confidence check looks at.
  std::vector<double> phase_vector_norms;
  std::vector<double> top_probabilities;
  // The answers' errors against the labels, for those the checks let
  // through and for those they refuse: what refusing costs and saves.
  ScoreAccumulator passed;
  ScoreAccumulator refused_scores;
  // Of the answers that pass, those whose slope contradicts their mode, by
  // kind (indexed by online::ModeSlopeDisagreement; kNone counts the rest),
  // and the errors of those that disagree.
  std::array<std::size_t, 4> by_disagreement{};
  ScoreAccumulator disagreeing;

  void merge(const CheckCounts& other);
};

// One sample's batch answer as the services would send it (phase from the
// phase vector, mode = argmax), and the checks it fails.
struct BatchAnswer {
  online::PhaseEstimateValues phase;
  online::ModeEstimateValues mode;
  std::uint16_t failed_checks = 0;
};
[[nodiscard]] BatchAnswer batch_answer(const nn::MatrixX<float>& phase_outputs, Eigen::Index phase_column,
                                       const nn::MatrixX<float>& mode_outputs, Eigen::Index mode_column,
                                       const online::EstimateBounds& bounds);

struct CheckRates {
  CheckCounts steady;       // more than the margin from a labelled mode change
  CheckCounts transitions;  // within it
};

// Both models over the recording with their own normalisation, every
// sample labelled LW, SA or SD checked as the services check it.
[[nodiscard]] CheckRates estimate_check_rates(const model::Model& estimator, const model::Model& classifier,
                                              const formats::Recording& recording,
                                              const signal::NormalizationStats& estimator_stats,
                                              const signal::NormalizationStats& classifier_stats,
                                              std::size_t margin_samples, const online::EstimateBounds& bounds);

}  // namespace gaitdds::offline::eval

#pragma once

#include <span>
#include <vector>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/signal/normalization.hpp"
#include "gaitdds/offline/eval/scores.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/realtime_names.hpp"
#include "gaitdds/offline/training/dataset.hpp"

namespace gaitdds::offline::eval {

// The paper's exclusion around labelled mode changes.
inline constexpr std::size_t kPaperTransitionMarginSamples = core::paper::kTransitionMarginSamples;

// One model scored on one recording, separately for steady gait (more than
// the margin away from every labelled mode change) and for the transition
// segments the paper leaves out.
struct ModelScores {
  ScoreAccumulator steady;
  ScoreAccumulator transitions;
};

// What a model answers for every sample of a recording whose window is
// ready: one column of `outputs` per entry of `sample_indices`, in real units
// (estimator: phase_x, phase_y, slope_deg; classifier: P(LW), P(SA), P(SD)).
struct RecordingPredictions {
  std::vector<std::size_t> sample_indices;
  nn::MatrixX<float> outputs;
};
[[nodiscard]] RecordingPredictions predict_recording(const model::Model& model, const formats::Recording& recording,
                                                     const signal::NormalizationStats& stats);

// The members' outputs averaged per sample (one member: the model's own)
// with the labels of each sample, for every sample whose window is ready;
// then averaged over `smoothing_samples` consecutive samples (1: as the
// network answers): a classifier's probabilities, as the classifier service's
// mode_smoothing_ms does, or an estimator's slope alone, as the estimator
// service's slope_smoothing_ms does. Every member must be of one kind with
// the same features; throws std::invalid_argument otherwise.
struct LabelledPredictions {
  training::LabelledWindows labelled;
  nn::MatrixX<float> outputs;  // one column per row of `labelled`
};
[[nodiscard]] LabelledPredictions predict_labelled(std::span<const model::Model> members,
                                                   const formats::Recording& recording,
                                                   const signal::NormalizationStats& stats, std::size_t margin_samples,
                                                   std::size_t smoothing_samples);

// One mode decision to score: the sample's label, whether it lies near a
// labelled mode change, whether it directly follows the previous decision's
// sample, and the mode decided (0 LW, 1 SA, 2 SD).
struct ModeDecision {
  formats::ModeLabel label;
  bool near_mode_change;
  bool follows_previous;
  std::size_t predicted;
};

// Mode accuracy of a recording's decisions, in order, steady gait and
// transitions apart; the transitions also time each labelled change of gait
// mode (Scores::mode_change_delay_median_ms).
[[nodiscard]] ModelScores score_mode_decisions(std::span<const ModeDecision> decisions, double sample_period_ms);

// Runs `model` over the recording in batches, with the recording's own
// normalisation `stats`, and scores every sample whose window is ready and
// whose label is known: phase and slope for an estimator (in a gait mode),
// mode for a classifier (labelled LW, SA or SD).
// The outputs are first averaged over `smoothing_samples` consecutive samples
// as predict_labelled does. The transitions also time each labelled change of
// gait mode (Scores::mode_change_delay_median_ms): a classifier's, to the
// first sample decided as the new mode; an estimator's, only the changes into
// SA or SD, to the first sample whose slope has come halfway to the stairs'
// labelled slope.
[[nodiscard]] ModelScores evaluate_model(const model::Model& model, const formats::Recording& recording,
                                         const signal::NormalizationStats& stats, std::size_t margin_samples,
                                         std::size_t smoothing_samples = 1);

// The same for an ensemble: the members' outputs averaged per sample (a
// classifier's probabilities, an estimator's phase vector and slope) before
// smoothing and scoring. Every member must be of one kind with the same
// features; throws std::invalid_argument otherwise.
[[nodiscard]] ModelScores evaluate_ensemble(std::span<const model::Model> members, const formats::Recording& recording,
                                            const signal::NormalizationStats& stats, std::size_t margin_samples,
                                            std::size_t smoothing_samples = 1);

}  // namespace gaitdds::offline::eval

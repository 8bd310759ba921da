#pragma once

#include <vector>

#include "gaitdds/core/eval/scores.hpp"
#include "gaitdds/core/io/recording.hpp"
#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/signal/normalization.hpp"

namespace gaitdds::core::eval {

// The paper's exclusion around labelled mode changes: 1.29 s = 258 samples at 200 Hz.
inline constexpr std::size_t kPaperTransitionMarginSamples = 258;

// One model scored on one recording, separately for steady gait (more than
// the margin away from every labelled mode change) and for the transition
// segments the paper leaves out.
struct ModelScores {
  ScoreAccumulator steady;
  ScoreAccumulator transitions;
};

// Runs `model` over the recording in batches, with the recording's own
// normalisation `stats`, and scores every sample whose window is ready and
// whose label is known: phase and slope for an estimator (in a gait mode),
// mode for a classifier (labelled LW, SA or SD).
// What a model answers for every sample of a recording whose window is
// ready: one column of `outputs` per entry of `sample_indices`, in real units
// (estimator: phase_x, phase_y, slope_deg; classifier: P(LW), P(SA), P(SD)).
struct RecordingPredictions {
  std::vector<std::size_t> sample_indices;
  nn::MatrixX<float> outputs;
};
[[nodiscard]] RecordingPredictions predict_recording(const model::Model& model, const io::Recording& recording,
                                                     const NormalizationStats& stats);

[[nodiscard]] ModelScores evaluate_model(const model::Model& model, const io::Recording& recording,
                                         const NormalizationStats& stats, std::size_t margin_samples);

}  // namespace gaitdds::core::eval

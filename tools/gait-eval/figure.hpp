#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/signal/normalization.hpp"
#include "gaitdds/offline/formats/estimate_table.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/plot/svg_figure.hpp"

namespace gaitdds::tools {

// What is drawn against the truth, one value per recording sample, NaN where
// there is no answer; `source` names where the answers come from (model ids).
struct FigureAnswers {
  std::string source;
  std::string mode_label = "classifier";  // the legend of the predicted mode
  std::optional<std::vector<double>> phase_percent, slope_deg;
  std::optional<std::array<std::vector<double>, 3>> mode_probabilities;  // LW, SA, SD
  std::optional<std::vector<double>> mode;                               // 0 LW, 1 SA, 2 SD
  std::optional<std::vector<double>> baseline_mode;
};

// A model and the recording's own normalisation for its features, as in the scores.
struct NormalizedModel {
  const core::model::Model* model = nullptr;
  core::signal::NormalizationStats stats;
};

struct FigureModels {
  std::optional<NormalizedModel> estimator, classifier, baseline;
};

// The models' answers to every sample of the recording.
[[nodiscard]] FigureAnswers model_answers(const offline::formats::Recording& recording, const FigureModels& models);

// The services' answers marked valid, from a recorded estimate table (the
// others are gaps: the prosthesis does not act on them).
[[nodiscard]] FigureAnswers recorded_answers(const offline::formats::Recording& recording,
                                             const offline::formats::EstimateTable& table, const std::string& source);

// The paper's Figures 3 and 4 for [from_s, to_s] of one recording: gait phase
// and stair slope against the truth, the mode probabilities, and the true and
// predicted mode.
[[nodiscard]] offline::plot::Figure prediction_figure(const offline::formats::Recording& recording,
                                                      const std::string& name, const FigureAnswers& answers,
                                                      double from_s, double to_s);

}  // namespace gaitdds::tools

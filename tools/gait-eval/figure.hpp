#pragma once

#include <optional>
#include <string>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/signal/normalization.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/plot/svg_figure.hpp"

namespace gaitdds::tools {

// A model and the recording's own normalisation for its features, as in the scores.
struct NormalizedModel {
  const core::model::Model* model = nullptr;
  core::signal::NormalizationStats stats;
};

struct FigureModels {
  std::optional<NormalizedModel> estimator, classifier, baseline;
};

// The paper's Figures 3 and 4 for [from_s, to_s] of one recording: gait phase
// and stair slope against the truth, the classifier's mode probabilities, and
// the true and predicted mode.
[[nodiscard]] offline::plot::Figure prediction_figure(const offline::formats::Recording& recording,
                                                      const std::string& name, const FigureModels& models,
                                                      double from_s, double to_s);

}  // namespace gaitdds::tools

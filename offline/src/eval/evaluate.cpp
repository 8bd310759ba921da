#include "gaitdds/offline/eval/evaluate.hpp"

#include <cmath>

#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/core/signal/preprocessor.hpp"
#include "gaitdds/offline/training/dataset.hpp"

namespace gaitdds::offline::eval {

namespace {

nn::MatrixX<float> predict_windows(const model::Model& model, const signal::WindowBatch& windows) {
  const Eigen::Map<const nn::MatrixX<float>> inputs(
      windows.inputs.data(), static_cast<Eigen::Index>(windows.input_size), static_cast<Eigen::Index>(windows.rows()));
  return model::predict_batch(model, inputs);
}

}  // namespace

RecordingPredictions predict_recording(const model::Model& model, const formats::Recording& recording,
                                       const signal::NormalizationStats& stats) {
  signal::WindowBatch windows = signal::build_windows(model.features, stats, recording.sagittal());
  RecordingPredictions result;
  result.outputs = predict_windows(model, windows);
  result.sample_indices = std::move(windows.sample_indices);
  return result;
}

ModelScores evaluate_model(const model::Model& model, const formats::Recording& recording,
                           const signal::NormalizationStats& stats, std::size_t margin_samples) {
  const training::LabelledWindows labelled =
      training::window_recording(recording, model.features, stats, margin_samples);
  const nn::MatrixX<float> outputs = predict_windows(model, labelled.windows);

  ModelScores result;
  for (std::size_t row = 0; row < labelled.windows.rows(); ++row) {
    ScoreAccumulator& target = labelled.near_mode_change[row] ? result.transitions : result.steady;
    const auto c = static_cast<Eigen::Index>(row);
    const formats::ModeLabel mode = labelled.mode[row];
    if (model.kind == model::ModelKind::Classifier) {
      if (formats::is_gait_mode(mode)) {
        Eigen::Index predicted = 0;
        outputs.col(c).maxCoeff(&predicted);
        target.add_mode(static_cast<std::size_t>(mode), static_cast<std::size_t>(predicted));
      }
      continue;
    }
    if (!formats::is_gait_mode(mode) && mode != formats::ModeLabel::Unlabelled) {
      continue;
    }
    if (!std::isnan(labelled.phase_percent[row])) {
      target.add_phase(labelled.phase_percent[row], signal::vector_to_phase({outputs(0, c), outputs(1, c)}));
    }
    if (!std::isnan(labelled.slope_deg[row])) {
      target.add_slope(labelled.slope_deg[row], outputs(2, c));
    }
  }
  return result;
}

}  // namespace gaitdds::offline::eval

#include "gaitdds/offline/eval/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>

#include "gaitdds/core/online/output_smoother.hpp"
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

// Each column replaced by the mean of the columns up to `window_samples`
// back, as the classifier service averages them: the average starts afresh
// where the rows stop being consecutive samples (a window restart).
void smooth_consecutive_rows(nn::MatrixX<float>& outputs, std::size_t window_samples,
                             const std::function<bool(std::size_t)>& follows_previous_row) {
  if (window_samples <= 1) {
    return;
  }
  online::OutputSmoother smoother(window_samples, static_cast<std::size_t>(outputs.rows()));
  for (Eigen::Index c = 0; c < outputs.cols(); ++c) {
    if (!follows_previous_row(static_cast<std::size_t>(c))) {
      smoother.reset();
    }
    const std::span<const float> mean = smoother.add({outputs.col(c).data(), static_cast<std::size_t>(outputs.rows())});
    std::copy(mean.begin(), mean.end(), outputs.col(c).data());
  }
}

// Times each labelled change from one gait mode to another: from the first
// sample of the new label to the first sample predicted as it.
class ModeChangeTimer {
 public:
  explicit ModeChangeTimer(double sample_period_ms) : sample_period_ms_(sample_period_ms) {}

  void step(bool consecutive, formats::ModeLabel label, std::size_t predicted, ScoreAccumulator& scores) {
    const bool changed = consecutive && formats::is_gait_mode(label) && formats::is_gait_mode(previous_label_) &&
                         label != previous_label_;
    if (pending_ && (!consecutive || label != pending_->label)) {
      scores.add_mode_change(std::nullopt);  // the label moved on (or the rows broke off) first
      pending_.reset();
    }
    previous_label_ = label;
    if (changed) {
      pending_ = Pending{label, 0};
    }
    if (!pending_) {
      return;
    }
    if (predicted == static_cast<std::size_t>(label)) {
      scores.add_mode_change(static_cast<double>(pending_->samples_since) * sample_period_ms_);
      pending_.reset();
    } else {
      ++pending_->samples_since;
    }
  }
  void finish(ScoreAccumulator& scores) {
    if (pending_) {
      scores.add_mode_change(std::nullopt);
      pending_.reset();
    }
  }

 private:
  struct Pending {
    formats::ModeLabel label;
    std::size_t samples_since;
  };
  double sample_period_ms_;
  formats::ModeLabel previous_label_ = formats::ModeLabel::Unlabelled;
  std::optional<Pending> pending_;
};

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
                           const signal::NormalizationStats& stats, std::size_t margin_samples,
                           std::size_t mode_smoothing_samples) {
  return evaluate_ensemble({&model, 1}, recording, stats, margin_samples, mode_smoothing_samples);
}

ModelScores evaluate_ensemble(std::span<const model::Model> members, const formats::Recording& recording,
                              const signal::NormalizationStats& stats, std::size_t margin_samples,
                              std::size_t mode_smoothing_samples) {
  if (members.empty()) {
    throw std::invalid_argument("an ensemble needs at least one model");
  }
  const model::Model& model = members.front();
  for (const model::Model& member : members) {
    if (member.kind != model.kind || member.features != model.features) {
      throw std::invalid_argument("the models of an ensemble must be of one kind with the same features");
    }
  }
  const training::LabelledWindows labelled =
      training::window_recording(recording, model.features, stats, margin_samples);
  nn::MatrixX<float> outputs = predict_windows(model, labelled.windows);
  for (const model::Model& member : members.subspan(1)) {
    outputs += predict_windows(member, labelled.windows);
  }
  if (members.size() > 1) {
    outputs /= static_cast<float>(members.size());
  }
  const std::vector<std::size_t>& samples = labelled.windows.sample_indices;
  const auto follows_previous_row = [&](std::size_t row) { return row > 0 && samples[row] == samples[row - 1] + 1; };
  const bool classifier = model.kind == model::ModelKind::Classifier;
  if (classifier) {
    smooth_consecutive_rows(outputs, mode_smoothing_samples, follows_previous_row);
  }

  ModelScores result;
  ModeChangeTimer mode_changes(1000.0 / model.features.sample_rate_hz);
  for (std::size_t row = 0; row < labelled.windows.rows(); ++row) {
    ScoreAccumulator& target = labelled.near_mode_change[row] ? result.transitions : result.steady;
    const auto c = static_cast<Eigen::Index>(row);
    const formats::ModeLabel mode = labelled.mode[row];
    if (classifier) {
      Eigen::Index predicted = 0;
      outputs.col(c).maxCoeff(&predicted);
      if (formats::is_gait_mode(mode)) {
        target.add_mode(static_cast<std::size_t>(mode), static_cast<std::size_t>(predicted));
      }
      mode_changes.step(follows_previous_row(row), mode, static_cast<std::size_t>(predicted), result.transitions);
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
  mode_changes.finish(result.transitions);
  return result;
}

}  // namespace gaitdds::offline::eval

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

namespace gaitdds::offline::eval {

namespace {

nn::MatrixX<float> predict_windows(const model::Model& model, const signal::WindowBatch& windows) {
  const Eigen::Map<const nn::MatrixX<float>> inputs(
      windows.inputs.data(), static_cast<Eigen::Index>(windows.input_size), static_cast<Eigen::Index>(windows.rows()));
  return model::predict_batch(model, inputs);
}

// Whether a window row's sample directly follows the previous row's (no
// window restart in between).
bool follows_previous_row(const std::vector<std::size_t>& sample_indices, std::size_t row) {
  return row > 0 && sample_indices[row] == sample_indices[row - 1] + 1;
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

LabelledPredictions predict_labelled(std::span<const model::Model> members, const formats::Recording& recording,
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
  LabelledPredictions result{training::window_recording(recording, model.features, stats, margin_samples), {}};
  result.outputs = predict_windows(model, result.labelled.windows);
  for (const model::Model& member : members.subspan(1)) {
    result.outputs += predict_windows(member, result.labelled.windows);
  }
  if (members.size() > 1) {
    result.outputs /= static_cast<float>(members.size());
  }
  if (model.kind == model::ModelKind::Classifier) {
    const std::vector<std::size_t>& samples = result.labelled.windows.sample_indices;
    smooth_consecutive_rows(result.outputs, mode_smoothing_samples,
                            [&](std::size_t row) { return follows_previous_row(samples, row); });
  }
  return result;
}

ModelScores score_mode_decisions(std::span<const ModeDecision> decisions, double sample_period_ms) {
  ModelScores result;
  ModeChangeTimer mode_changes(sample_period_ms);
  for (const ModeDecision& d : decisions) {
    if (formats::is_gait_mode(d.label)) {
      (d.near_mode_change ? result.transitions : result.steady)
          .add_mode(static_cast<std::size_t>(d.label), d.predicted);
    }
    mode_changes.step(d.follows_previous, d.label, d.predicted, result.transitions);
  }
  mode_changes.finish(result.transitions);
  return result;
}

ModelScores evaluate_ensemble(std::span<const model::Model> members, const formats::Recording& recording,
                              const signal::NormalizationStats& stats, std::size_t margin_samples,
                              std::size_t mode_smoothing_samples) {
  const LabelledPredictions predictions =
      predict_labelled(members, recording, stats, margin_samples, mode_smoothing_samples);
  const training::LabelledWindows& labelled = predictions.labelled;
  const nn::MatrixX<float>& outputs = predictions.outputs;
  const std::vector<std::size_t>& samples = labelled.windows.sample_indices;
  if (members.front().kind == model::ModelKind::Classifier) {
    std::vector<ModeDecision> decisions;
    decisions.reserve(labelled.windows.rows());
    for (std::size_t row = 0; row < labelled.windows.rows(); ++row) {
      Eigen::Index predicted = 0;
      outputs.col(static_cast<Eigen::Index>(row)).maxCoeff(&predicted);
      decisions.push_back({labelled.mode[row], labelled.near_mode_change[row], follows_previous_row(samples, row),
                           static_cast<std::size_t>(predicted)});
    }
    return score_mode_decisions(decisions, 1000.0 / members.front().features.sample_rate_hz);
  }

  ModelScores result;
  for (std::size_t row = 0; row < labelled.windows.rows(); ++row) {
    ScoreAccumulator& target = labelled.near_mode_change[row] ? result.transitions : result.steady;
    const auto c = static_cast<Eigen::Index>(row);
    const formats::ModeLabel mode = labelled.mode[row];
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

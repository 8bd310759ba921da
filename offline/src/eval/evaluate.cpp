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

// Each column's outputs from `first_averaged_output` on replaced by their
// mean over the columns up to `window_samples` back, as the services average
// them: the average starts afresh where the rows stop being consecutive
// samples (a window restart).
void smooth_consecutive_rows(nn::MatrixX<float>& outputs, std::size_t window_samples, std::size_t first_averaged_output,
                             const std::function<bool(std::size_t)>& follows_previous_row) {
  if (window_samples <= 1) {
    return;
  }
  online::OutputSmoother smoother(window_samples, static_cast<std::size_t>(outputs.rows()), first_averaged_output);
  for (Eigen::Index c = 0; c < outputs.cols(); ++c) {
    if (!follows_previous_row(static_cast<std::size_t>(c))) {
      smoother.reset();
    }
    const std::span<const float> mean = smoother.add({outputs.col(c).data(), static_cast<std::size_t>(outputs.rows())});
    std::copy(mean.begin(), mean.end(), outputs.col(c).data());
  }
}

// The row of an estimator's outputs that holds its slope.
constexpr auto kSlopeRow = static_cast<Eigen::Index>(model::kEstimatorSlopeOutput);

// Whether an estimated slope has come at least halfway from level to the
// labelled slope of a stair mode (for stairs labelled without a slope: has
// the mode's sign): when a change into stairs counts as followed. Half the
// step is the usual rise time of a step response; the sign alone is right by
// chance on about half the samples of level walking.
bool halfway_to_stair_slope(formats::ModeLabel mode, double truth_deg, float estimate_deg) {
  if (mode != formats::ModeLabel::StairAscent && mode != formats::ModeLabel::StairDescent) {
    return false;
  }
  const double target_deg = std::isnan(truth_deg) ? 0.0 : 0.5 * truth_deg;
  return mode == formats::ModeLabel::StairAscent ? estimate_deg > target_deg : estimate_deg < target_deg;
}

// Which labelled changes of gait mode a timer times.
enum class TimedChanges {
  Any,         // a classifier's: into every gait mode
  IntoStairs,  // an estimator's slope: into SA or SD (level walking has no stair slope to reach)
};

// Times each labelled change from one gait mode to another: from the first
// sample of the new label to the first sample predicted as it.
class ModeChangeTimer {
 public:
  ModeChangeTimer(double sample_period_ms, TimedChanges timed) : sample_period_ms_(sample_period_ms), timed_(timed) {}

  void step(bool consecutive, formats::ModeLabel label, std::size_t predicted, ScoreAccumulator& scores) {
    const bool timed = timed_ == TimedChanges::Any || label != formats::ModeLabel::LevelWalking;
    const bool changed = consecutive && formats::is_gait_mode(label) && formats::is_gait_mode(previous_label_) &&
                         label != previous_label_ && timed;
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
  TimedChanges timed_;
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
                                     std::size_t smoothing_samples) {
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
  const std::vector<std::size_t>& samples = result.labelled.windows.sample_indices;
  const auto follows = [&](std::size_t row) { return follows_previous_row(samples, row); };
  smooth_consecutive_rows(result.outputs, smoothing_samples, online::first_averaged_output(model.kind), follows);
  return result;
}

ModelScores score_mode_decisions(std::span<const ModeDecision> decisions, double sample_period_ms) {
  ModelScores result;
  ModeChangeTimer mode_changes(sample_period_ms, TimedChanges::Any);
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
                              std::size_t smoothing_samples) {
  const LabelledPredictions predictions =
      predict_labelled(members, recording, stats, margin_samples, smoothing_samples);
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
  ModeChangeTimer stair_changes(1000.0 / members.front().features.sample_rate_hz, TimedChanges::IntoStairs);
  for (std::size_t row = 0; row < labelled.windows.rows(); ++row) {
    ScoreAccumulator& target = labelled.near_mode_change[row] ? result.transitions : result.steady;
    const auto c = static_cast<Eigen::Index>(row);
    const formats::ModeLabel mode = labelled.mode[row];
    const formats::ModeLabel followed = halfway_to_stair_slope(mode, labelled.slope_deg[row], outputs(kSlopeRow, c))
                                            ? mode
                                            : formats::ModeLabel::LevelWalking;
    stair_changes.step(follows_previous_row(samples, row), mode, static_cast<std::size_t>(followed),
                       result.transitions);
    if (!formats::is_gait_mode(mode) && mode != formats::ModeLabel::Unlabelled) {
      continue;
    }
    if (!std::isnan(labelled.phase_percent[row])) {
      target.add_phase(labelled.phase_percent[row], signal::vector_to_phase({outputs(0, c), outputs(1, c)}));
    }
    if (!std::isnan(labelled.slope_deg[row])) {
      target.add_slope(labelled.slope_deg[row], outputs(kSlopeRow, c));
    }
  }
  stair_changes.finish(result.transitions);
  return result;
}

}  // namespace gaitdds::offline::eval

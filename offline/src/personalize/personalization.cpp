#include "gaitdds/offline/personalize/personalization.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/offline/training/train_model.hpp"

namespace gaitdds::offline::personalize {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSlopeMaeToleranceDeg = 0.5;  // a personal estimator may trade this much slope for phase
constexpr std::array<const char*, 3> kModeWords = {"level walking", "stair ascent", "stair descent"};

void clear_labels(formats::Recording& r, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to && i < r.size(); ++i) {
    r.phase_percent[i] = kNaN;
    r.slope_deg[i] = kNaN;
    r.mode[i] = formats::ModeLabel::Unlabelled;
  }
}

std::string format(const char* pattern, double a, double b) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

eval::Scores held_out_scores(const model::Model& model, const WalkSplit& split,
                             const signal::NormalizationStats& stats) {
  eval::ModelScores scores = eval::evaluate_model(model, split.held_out, stats, eval::kPaperTransitionMarginSamples);
  scores.steady.merge(scores.transitions);  // the held-out part is scored whole: its splits are not mode changes
  return scores.steady.scores();
}

training::TrainConfig fine_tuning_config(const model::Model& generic, const std::filesystem::path& generic_path,
                                         const PersonalizationSettings& settings) {
  training::TrainConfig config;
  const bool estimator = generic.kind == model::ModelKind::Estimator;
  config.role = estimator ? training::NetworkRole::Estimator : training::NetworkRole::Classifier;
  config.model_id = generic.model_id + "-personal";
  config.features = generic.features;
  config.options = generic.training.options;
  config.options.max_epochs = settings.max_epochs;
  config.options.seed = settings.seed;
  config.options.threads = settings.threads;
  config.balance_modes = !estimator;  // stairs are the minority of a calibration walk as of any walk
  config.normalization_margin_samples = settings.normalization_margin_samples;
  config.initial_model = generic_path;
  return config;
}

}  // namespace

WalkSplit split_walk(const formats::Recording& labelled, double held_out_fraction, std::size_t guard_samples) {
  WalkSplit split{labelled, labelled, labelled};
  const std::size_t n = labelled.size();
  std::size_t start = 0;
  while (start < n) {
    std::size_t end = start + 1;
    while (end < n && labelled.mode[end] == labelled.mode[start]) {
      ++end;
    }
    if (!formats::is_gait_mode(labelled.mode[start])) {
      clear_labels(split.fit, start, end);
      clear_labels(split.held_out, start, end);
    } else {
      const auto held = static_cast<std::size_t>(std::lround(held_out_fraction * static_cast<double>(end - start)));
      const std::size_t cut = end - held;
      clear_labels(split.fit, start, start + guard_samples);  // the other part's windows reach this far
      clear_labels(split.fit, std::max(start, cut >= guard_samples ? cut - guard_samples : 0), end);
      clear_labels(split.held_out, start, cut + guard_samples);
    }
    start = end;
  }
  return split;
}

std::optional<std::string> walk_refusal(const formats::Recording& labelled, const PersonalizationSettings& settings) {
  std::array<std::size_t, 3> samples{};
  for (const formats::ModeLabel m : labelled.mode) {
    if (formats::is_gait_mode(m)) {
      ++samples[static_cast<std::size_t>(m)];
    }
  }
  const double rate_hz = labelled.metadata.sample_rate_hz;
  const double total_s = static_cast<double>(samples[0] + samples[1] + samples[2]) / rate_hz;
  if (total_s == 0.0) {
    return "the walk has no mode labels: press the mode button at the start of the walk and at every change of mode "
           "(gait/mode_label)";
  }
  if (total_s < settings.min_walk_s) {
    return format("the walk has %.1f s of labelled walking and stairs; at least %.0f s are needed", total_s,
                  settings.min_walk_s);
  }
  for (std::size_t m = 0; m < samples.size(); ++m) {
    const double mode_s = static_cast<double>(samples[m]) / rate_hz;
    if (mode_s < settings.min_mode_s) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "the walk has %.1f s of %s; at least %.0f s of each of level walking, stair ascent and stair "
                    "descent are needed",
                    mode_s, kModeWords[m], settings.min_mode_s);
      return text;
    }
  }
  return std::nullopt;
}

std::optional<std::string> reason_to_keep_generic(model::ModelKind kind, const eval::Scores& generic,
                                                  const eval::Scores& personal) {
  if (kind == model::ModelKind::Estimator) {
    if (!(personal.phase_mae_percent < generic.phase_mae_percent)) {
      return format("phase MAE on the held-out part %.2f %%, not better than the generic %.2f %%",
                    personal.phase_mae_percent, generic.phase_mae_percent);
    }
    if (personal.slope_mae_deg > generic.slope_mae_deg + kSlopeMaeToleranceDeg) {
      return format("slope MAE on the held-out part %.2f°, worse than the generic %.2f°", personal.slope_mae_deg,
                    generic.slope_mae_deg);
    }
    return std::nullopt;
  }
  if (!(personal.balanced_accuracy > generic.balanced_accuracy)) {
    return format("balanced accuracy on the held-out part %.2f %%, not better than the generic %.2f %%",
                  100.0 * personal.balanced_accuracy, 100.0 * generic.balanced_accuracy);
  }
  return std::nullopt;
}

NetworkOutcome personalize_network(const std::filesystem::path& generic_path, const WalkSplit& split,
                                   std::size_t phase_labelled_strides, const PersonalizationSettings& settings,
                                   const Progress& progress) {
  NetworkOutcome outcome;
  outcome.model = model::load_model(generic_path);
  const model::Model& generic = outcome.model;
  const bool estimator = generic.kind == model::ModelKind::Estimator;
  const std::size_t min_normalization_samples =
      static_cast<std::size_t>(settings.min_mode_s * split.whole.metadata.sample_rate_hz);
  const signal::NormalizationStats stats = training::level_walking_normalization(
      split.whole, generic.features, settings.normalization_margin_samples, min_normalization_samples);
  outcome.generic_on_held_out = held_out_scores(generic, split, stats);
  if (estimator && phase_labelled_strides < settings.min_strides) {
    outcome.reason = std::to_string(phase_labelled_strides) + " phase-labelled strides, fewer than the " +
                     std::to_string(settings.min_strides) + " needed: kept generic";
    return outcome;
  }
  const training::TrainConfig config = fine_tuning_config(generic, generic_path, settings);
  const auto windows_of = [&](const formats::Recording& part) {
    return std::vector<training::LabelledWindows>{
        training::window_recording(part, generic.features, stats, settings.normalization_margin_samples)};
  };
  training::Dataset fit = training::make_dataset(generic.kind, windows_of(split.fit), false, config.mode_balancing());
  training::Dataset held_out = training::make_dataset(generic.kind, windows_of(split.held_out), false);
  if (fit.samples() == 0 || held_out.samples() == 0) {
    outcome.reason = "no labelled samples to fit or to hold out: kept generic";
    return outcome;
  }
  training::TrainingHooks hooks;
  hooks.on_epoch = [&](const training::EpochReport& e) {
    progress(format("  epoch %.0f: held-out loss %.5f", static_cast<double>(e.epoch), e.validation_loss));
  };
  training::TrainedModel personal = training::train_model(config, std::move(fit), std::move(held_out), hooks);
  outcome.epochs_run = personal.result.history.size();
  outcome.best_epoch = personal.result.best_epoch;
  if (outcome.best_epoch == 0) {
    outcome.reason = "training stopped before its first epoch: kept generic";
    return outcome;
  }
  outcome.personal_on_held_out = held_out_scores(personal.model, split, stats);
  if (const std::optional<std::string> worse =
          reason_to_keep_generic(generic.kind, outcome.generic_on_held_out, outcome.personal_on_held_out)) {
    outcome.reason = *worse + ": kept generic";
    return outcome;
  }
  outcome.personalised = true;
  outcome.reason = "better on the held-out part (epoch " + std::to_string(outcome.best_epoch) + " of " +
                   std::to_string(outcome.epochs_run) + ")";
  outcome.model = std::move(personal.model);
  return outcome;
}

}  // namespace gaitdds::offline::personalize

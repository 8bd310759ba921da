#pragma once

// Fine-tuning the generic networks on one person's calibration walk, with the
// safeguards a clinic needs (docs/personalization.md): a walk too short or
// without stairs is refused with the reason; a held-out part of the walk stops
// the training early and decides whether a personal network is kept; a
// network that is not better on it than the generic one is not replaced.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/offline/eval/scores.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/training/train_config.hpp"

namespace gaitdds::offline::personalize {

struct PersonalizationSettings {
  double min_walk_s = 60.0;         // labelled LW + SA + SD together
  double min_mode_s = 10.0;         // of each of LW, SA and SD
  double held_out_fraction = 0.25;  // the end of every stretch of one mode
  std::size_t min_strides = 20;     // phase-labelled strides for the estimator
  std::size_t normalization_margin_samples = 50;
  std::size_t max_epochs = 50;
  std::uint64_t seed = 1;
  int threads = 1;
};

// The walk's labelled samples in two disjoint parts over the same signal: the
// last held_out_fraction of every stretch of one mode is held out, the rest is
// fitted; on both sides of every split `guard_samples` are in neither, so no
// network window sees both parts' labels. Both recordings keep every sample
// (the filters and the normalisation run over the whole walk, as live).
struct WalkSplit {
  formats::Recording whole;  // every label: the walk's own normalisation comes from all its level walking
  formats::Recording fit;
  formats::Recording held_out;
};
[[nodiscard]] WalkSplit split_walk(const formats::Recording& labelled, double held_out_fraction,
                                   std::size_t guard_samples);

// Why the labelled walk cannot personalise a classifier, in words for the
// person who recorded it; nullopt if it can.
[[nodiscard]] std::optional<std::string> walk_refusal(const formats::Recording& labelled,
                                                      const PersonalizationSettings& settings);

// What happened to one network.
struct NetworkOutcome {
  bool personalised = false;
  std::string reason;  // why it was kept generic, or how the personal one was chosen
  eval::Scores generic_on_held_out;
  eval::Scores personal_on_held_out;  // empty when no training ran
  std::size_t best_epoch = 0, epochs_run = 0;
  model::Model model;  // the one to deploy: personal or the generic one
};

// Why a personal network scoring `personal` on the held-out part must not
// replace the generic one scoring `generic` (nullopt: it may): an estimator
// must have a lower phase MAE and a slope MAE at most 0.5° worse, a classifier
// a higher balanced accuracy.
[[nodiscard]] std::optional<std::string> reason_to_keep_generic(model::ModelKind kind, const eval::Scores& generic,
                                                                const eval::Scores& personal);

using Progress = std::function<void(const std::string& line)>;

// Fine-tunes `generic` (read from `generic_path`) on split.fit with early
// stopping on split.held_out, and keeps the result unless
// reason_to_keep_generic says otherwise on split.held_out. A walk with fewer
// than min_strides phase-labelled strides leaves the estimator generic.
[[nodiscard]] NetworkOutcome personalize_network(const std::filesystem::path& generic_path, const WalkSplit& split,
                                                 std::size_t phase_labelled_strides,
                                                 const PersonalizationSettings& settings, const Progress& progress);

}  // namespace gaitdds::offline::personalize

#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/signal/normalization.hpp"
#include "gaitdds/core/signal/preprocessor.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/realtime_names.hpp"
#include "gaitdds/offline/training/trainer.hpp"

namespace gaitdds::offline::training {

// true where a sample lies within `margin_samples` of a change of the mode
// label (either side): the paper excludes 258 samples (1.29 s) around every
// labelled mode change when it scores continuous recordings.
[[nodiscard]] std::vector<bool> near_mode_change(const std::vector<formats::ModeLabel>& mode,
                                                 std::size_t margin_samples);

// The paper's per-recording normalisation: statistics of the raw features
// over the recording's own level walking (mode LW, away from mode changes by
// `margin_samples`). Throws NormalizationError prefixed with the recording's
// subject and device if there is too little level walking.
[[nodiscard]] signal::NormalizationStats level_walking_normalization(const formats::Recording& recording,
                                                                     const signal::FeatureConfig& features,
                                                                     std::size_t margin_samples,
                                                                     std::size_t min_samples);

// Whose level walking normalises a recording: its own (the paper), or that of
// every recording of the same subject and device in the set — one session with
// the sensor in one place, as the services' calibration walk normalises it
// (docs/training.md#normalisation).
enum class NormalizationScope { Recording, Device };
[[nodiscard]] std::optional<NormalizationScope> parse_normalization_scope(
    std::string_view text);  // "recording", "device"

// Too little level walking for recording `recording_index` of a set (its
// subject and device are in the message).
class SetNormalizationError : public signal::NormalizationError {
 public:
  SetNormalizationError(std::size_t index, const std::string& message)
      : signal::NormalizationError(message), recording_index(index) {}
  std::size_t recording_index;
};

// One normalisation per recording of `recordings`, by `scope`. Throws
// SetNormalizationError.
[[nodiscard]] std::vector<signal::NormalizationStats> set_normalization(
    const std::vector<formats::Recording>& recordings, const signal::FeatureConfig& features,
    std::size_t margin_samples, std::size_t min_samples, NormalizationScope scope);

// set_normalization of recordings read from `paths` (in the same order); throws
// std::runtime_error "<path>: <problem>" for the recording that falls short.
[[nodiscard]] std::vector<signal::NormalizationStats> set_normalization_of_files(
    const std::vector<formats::Recording>& recordings, const std::vector<std::filesystem::path>& paths,
    const signal::FeatureConfig& features, std::size_t margin_samples, std::size_t min_samples,
    NormalizationScope scope);

// Network inputs of one recording with the labels of the sample that
// completed each window.
struct LabelledWindows {
  signal::WindowBatch windows;
  std::vector<double> phase_percent;     // per row, NaN unknown
  std::vector<double> slope_deg;         // per row, NaN unknown
  std::vector<formats::ModeLabel> mode;  // per row
  std::vector<bool> near_mode_change;    // per row
};

[[nodiscard]] LabelledWindows window_recording(const formats::Recording& recording,
                                               const signal::FeatureConfig& features,
                                               const signal::NormalizationStats& stats, std::size_t margin_samples);

// How a classifier's data set treats the modes' unequal counts (stairs are
// a fifth of most walks):
//  Thin: each mode's rows are thinned evenly to about the rarest mode's count;
//  Weight: every row is kept, weighted (in the mask, which the cross-entropy
//          reads as sample weights) by count / (modes × its mode's count), so
//          each mode weighs the same and the mean weight is 1.
enum class ModeBalancing { None, Thin, Weight };

// Which rows become training samples, and with which targets:
//  estimator: rows in a gait mode (or unlabelled) with a known phase or
//             slope; targets (cos, sin of the phase, slope), unknowns masked.
//  classifier: rows labelled LW, SA or SD; one-hot targets.
// Rows near a mode change are left out when skip_near_mode_change is set.
// `balancing` applies to a classifier only.
[[nodiscard]] training::Dataset make_dataset(model::ModelKind kind, const std::vector<LabelledWindows>& recordings,
                                             bool skip_near_mode_change, ModeBalancing balancing = ModeBalancing::None);

}  // namespace gaitdds::offline::training

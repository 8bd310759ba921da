#include "gaitdds/offline/training/dataset.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <utility>

#include "gaitdds/core/signal/gait_phase.hpp"

namespace gaitdds::offline::training {

std::vector<bool> near_mode_change(const std::vector<formats::ModeLabel>& mode, std::size_t margin_samples) {
  std::vector<bool> near(mode.size(), false);
  for (std::size_t i = 1; i < mode.size(); ++i) {
    if (mode[i] == mode[i - 1]) {
      continue;
    }
    const std::size_t first = i > margin_samples ? i - margin_samples : 0;
    const std::size_t last = std::min(mode.size(), i + margin_samples);
    for (std::size_t k = first; k < last; ++k) {
      near[k] = true;
    }
  }
  return near;
}

namespace {

void add_level_walking(signal::NormalizationAccumulator& accumulator, const formats::Recording& recording,
                       const signal::FeatureConfig& features, std::size_t margin_samples) {
  const auto raw = signal::extract_features(features, recording.sagittal());
  const std::vector<bool> near = near_mode_change(recording.mode, margin_samples);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] && recording.mode[i] == formats::ModeLabel::LevelWalking && !near[i]) {
      accumulator.add(*raw[i]);
    }
  }
}

signal::NormalizationStats finish_for(const signal::NormalizationAccumulator& accumulator,
                                      const formats::Recording& recording, std::size_t min_samples) {
  try {
    return accumulator.finish(min_samples);
  } catch (const signal::NormalizationError& e) {
    const bool labelled = std::any_of(recording.mode.begin(), recording.mode.end(),
                                      [](formats::ModeLabel m) { return formats::is_gait_mode(m); });
    const std::string why = labelled ? e.what()
                                     : "no mode labels, so no level walking to normalise by (label the modes with "
                                       "gait-label, e.g. --mode-from-button, or write a mode column)";
    throw signal::NormalizationError("subject " + recording.metadata.subject + ", device " +
                                     recording.metadata.device_id + ": " + why);
  }
}

}  // namespace

signal::NormalizationStats level_walking_normalization(const formats::Recording& recording,
                                                       const signal::FeatureConfig& features,
                                                       std::size_t margin_samples, std::size_t min_samples) {
  signal::NormalizationAccumulator accumulator;
  add_level_walking(accumulator, recording, features, margin_samples);
  return finish_for(accumulator, recording, min_samples);
}

std::optional<NormalizationScope> parse_normalization_scope(std::string_view text) {
  if (text == "recording") {
    return NormalizationScope::Recording;
  }
  if (text == "device") {
    return NormalizationScope::Device;
  }
  return std::nullopt;
}

std::vector<signal::NormalizationStats> set_normalization(const std::vector<formats::Recording>& recordings,
                                                          const signal::FeatureConfig& features,
                                                          std::size_t margin_samples, std::size_t min_samples,
                                                          NormalizationScope scope) {
  const auto session_of = [&](const formats::Recording& r) {
    return scope == NormalizationScope::Device ? std::pair{r.metadata.subject, r.metadata.device_id}
                                               : std::pair{std::to_string(&r - recordings.data()), std::string()};
  };
  std::map<std::pair<std::string, std::string>, signal::NormalizationAccumulator> sessions;
  for (const formats::Recording& r : recordings) {
    add_level_walking(sessions[session_of(r)], r, features, margin_samples);
  }
  std::vector<signal::NormalizationStats> stats;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    try {
      stats.push_back(finish_for(sessions.at(session_of(recordings[i])), recordings[i], min_samples));
    } catch (const signal::NormalizationError& e) {
      throw SetNormalizationError(i, e.what());
    }
  }
  return stats;
}

std::vector<signal::NormalizationStats> set_normalization_of_files(const std::vector<formats::Recording>& recordings,
                                                                   const std::vector<std::filesystem::path>& paths,
                                                                   const signal::FeatureConfig& features,
                                                                   std::size_t margin_samples, std::size_t min_samples,
                                                                   NormalizationScope scope) {
  try {
    return set_normalization(recordings, features, margin_samples, min_samples, scope);
  } catch (const SetNormalizationError& e) {
    throw std::runtime_error(paths.at(e.recording_index).string() + ": " + e.what());
  }
}

LabelledWindows window_recording(const formats::Recording& recording, const signal::FeatureConfig& features,
                                 const signal::NormalizationStats& stats, std::size_t margin_samples) {
  LabelledWindows out;
  out.windows = signal::build_windows(features, stats, recording.sagittal());
  const std::vector<bool> near = near_mode_change(recording.mode, margin_samples);
  for (const std::size_t i : out.windows.sample_indices) {
    out.phase_percent.push_back(recording.phase_percent[i]);
    out.slope_deg.push_back(recording.slope_deg[i]);
    out.mode.push_back(recording.mode[i]);
    out.near_mode_change.push_back(near[i]);
  }
  return out;
}

namespace {

bool estimator_row(const LabelledWindows& r, std::size_t row) {
  const formats::ModeLabel m = r.mode[row];
  const bool walking = formats::is_gait_mode(m) || m == formats::ModeLabel::Unlabelled;
  return walking && (!std::isnan(r.phase_percent[row]) || !std::isnan(r.slope_deg[row]));
}

bool classifier_row(const LabelledWindows& r, std::size_t row) { return formats::is_gait_mode(r.mode[row]); }

}  // namespace

namespace {

using SelectedRow = std::pair<const LabelledWindows*, std::size_t>;

// Thins each mode's rows evenly (every k-th) to about the count of the rarest mode.
std::vector<SelectedRow> balance_modes(const std::vector<SelectedRow>& rows) {
  std::array<std::size_t, 3> count{};
  for (const auto& [r, row] : rows) {
    ++count[static_cast<std::size_t>(r->mode[row])];
  }
  std::size_t rarest = rows.size();
  for (const std::size_t c : count) {
    rarest = c > 0 ? std::min(rarest, c) : rarest;
  }
  std::array<double, 3> keep_every{};
  for (std::size_t m = 0; m < 3; ++m) {
    keep_every[m] = count[m] > 0 ? static_cast<double>(count[m]) / static_cast<double>(rarest) : 1.0;
  }
  std::array<double, 3> next{};
  std::array<std::size_t, 3> seen{};
  std::vector<SelectedRow> kept;
  for (const auto& selected : rows) {
    const auto m = static_cast<std::size_t>(selected.first->mode[selected.second]);
    if (static_cast<double>(seen[m]++) >= next[m]) {
      kept.push_back(selected);
      next[m] += keep_every[m];
    }
  }
  return kept;
}

}  // namespace

training::Dataset make_dataset(model::ModelKind kind, const std::vector<LabelledWindows>& recordings,
                               bool skip_near_mode_change, ModeBalancing balancing) {
  const bool estimator = kind == model::ModelKind::Estimator;
  std::vector<SelectedRow> rows;
  std::size_t input_size = 0;
  for (const auto& r : recordings) {
    input_size = r.windows.input_size;
    for (std::size_t row = 0; row < r.windows.rows(); ++row) {
      if (skip_near_mode_change && r.near_mode_change[row]) {
        continue;
      }
      if (estimator ? estimator_row(r, row) : classifier_row(r, row)) {
        rows.emplace_back(&r, row);
      }
    }
  }
  if (balancing == ModeBalancing::Thin && !estimator) {
    rows = balance_modes(rows);
  }
  training::Dataset d;
  const auto columns = static_cast<Eigen::Index>(rows.size());
  d.inputs.resize(static_cast<Eigen::Index>(input_size), columns);
  d.targets = nn::MatrixX<float>::Zero(3, columns);
  if (estimator) {
    d.mask = nn::MatrixX<float>::Ones(3, columns);
  }
  for (Eigen::Index column = 0; column < columns; ++column) {
    const auto& [r, row] = rows[static_cast<std::size_t>(column)];
    std::memcpy(d.inputs.col(column).data(), r->windows.row(row).data(), input_size * sizeof(float));
    if (estimator) {
      if (std::isnan(r->phase_percent[row])) {
        d.mask(0, column) = d.mask(1, column) = 0.0F;
      } else {
        const signal::PhaseVector v = signal::phase_to_vector(r->phase_percent[row]);
        d.targets(0, column) = static_cast<float>(v.x);
        d.targets(1, column) = static_cast<float>(v.y);
      }
      if (std::isnan(r->slope_deg[row])) {
        d.mask(2, column) = 0.0F;
      } else {
        d.targets(2, column) = static_cast<float>(r->slope_deg[row]);
      }
    } else {
      d.targets(static_cast<Eigen::Index>(r->mode[row]), column) = 1.0F;
    }
  }
  if (balancing == ModeBalancing::Weight && !estimator && columns > 0) {
    const Eigen::VectorXf count_per_mode = d.targets.rowwise().sum();
    const auto modes_present = static_cast<float>((count_per_mode.array() > 0.0F).count());
    const Eigen::VectorXf weight_per_mode =
        (count_per_mode.array() > 0.0F)
            .select(static_cast<float>(columns) / (modes_present * count_per_mode.array()), 0.0F);
    const Eigen::RowVectorXf weight = weight_per_mode.transpose() * d.targets;  // one-hot: the row's mode's weight
    d.mask = weight.replicate(3, 1);
  }
  return d;
}

}  // namespace gaitdds::offline::training

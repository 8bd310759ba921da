#include "gaitdds/core/training/dataset.hpp"

#include <cmath>
#include <cstring>

#include "gaitdds/core/signal/gait_phase.hpp"

namespace gaitdds::core::training {

std::vector<bool> near_mode_change(const std::vector<io::ModeLabel>& mode, std::size_t margin_samples) {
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

NormalizationStats level_walking_normalization(const io::Recording& recording, const FeatureConfig& features,
                                               std::size_t margin_samples, std::size_t min_samples) {
  const auto raw = extract_features(features, recording.sagittal());
  const std::vector<bool> near = near_mode_change(recording.mode, margin_samples);
  NormalizationAccumulator accumulator;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] && recording.mode[i] == io::ModeLabel::LevelWalking && !near[i]) {
      accumulator.add(*raw[i]);
    }
  }
  try {
    return accumulator.finish(min_samples);
  } catch (const NormalizationError& e) {
    throw NormalizationError("subject " + recording.metadata.subject + ", device " + recording.metadata.device_id +
                             ": " + e.what());
  }
}

LabelledWindows window_recording(const io::Recording& recording, const FeatureConfig& features,
                                 const NormalizationStats& stats, std::size_t margin_samples) {
  LabelledWindows out;
  out.windows = build_windows(features, stats, recording.sagittal());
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
  const io::ModeLabel m = r.mode[row];
  const bool walking = io::is_gait_mode(m) || m == io::ModeLabel::Unlabelled;
  return walking && (!std::isnan(r.phase_percent[row]) || !std::isnan(r.slope_deg[row]));
}

bool classifier_row(const LabelledWindows& r, std::size_t row) { return io::is_gait_mode(r.mode[row]); }

}  // namespace

nn::Dataset make_dataset(model::ModelKind kind, const std::vector<LabelledWindows>& recordings,
                         bool skip_near_mode_change) {
  const bool estimator = kind == model::ModelKind::Estimator;
  const auto take = [&](const LabelledWindows& r, std::size_t row) {
    if (skip_near_mode_change && r.near_mode_change[row]) {
      return false;
    }
    return estimator ? estimator_row(r, row) : classifier_row(r, row);
  };
  std::size_t rows = 0;
  std::size_t input_size = 0;
  for (const auto& r : recordings) {
    input_size = r.windows.input_size;
    for (std::size_t row = 0; row < r.windows.rows(); ++row) {
      rows += take(r, row) ? 1U : 0U;
    }
  }
  nn::Dataset d;
  d.inputs.resize(static_cast<Eigen::Index>(input_size), static_cast<Eigen::Index>(rows));
  d.targets = nn::MatrixX<float>::Zero(3, static_cast<Eigen::Index>(rows));
  if (estimator) {
    d.mask = nn::MatrixX<float>::Ones(3, static_cast<Eigen::Index>(rows));
  }
  Eigen::Index column = 0;
  for (const auto& r : recordings) {
    for (std::size_t row = 0; row < r.windows.rows(); ++row) {
      if (!take(r, row)) {
        continue;
      }
      std::memcpy(d.inputs.col(column).data(), r.windows.row(row).data(), input_size * sizeof(float));
      if (estimator) {
        if (std::isnan(r.phase_percent[row])) {
          d.mask(0, column) = d.mask(1, column) = 0.0F;
        } else {
          const PhaseVector v = phase_to_vector(r.phase_percent[row]);
          d.targets(0, column) = static_cast<float>(v.x);
          d.targets(1, column) = static_cast<float>(v.y);
        }
        if (std::isnan(r.slope_deg[row])) {
          d.mask(2, column) = 0.0F;
        } else {
          d.targets(2, column) = static_cast<float>(r.slope_deg[row]);
        }
      } else {
        d.targets(static_cast<Eigen::Index>(r.mode[row]), column) = 1.0F;
      }
      ++column;
    }
  }
  return d;
}

std::vector<std::string> output_names(model::ModelKind kind) {
  if (kind == model::ModelKind::Estimator) {
    return {"phase_x", "phase_y", "slope_deg"};
  }
  return {"LW", "SA", "SD"};
}

}  // namespace gaitdds::core::training

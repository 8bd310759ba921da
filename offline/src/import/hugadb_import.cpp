#include "gaitdds/offline/import/hugadb_import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "gaitdds/offline/import/resample.hpp"
#include "gaitdds/offline/training/dataset.hpp"

namespace gaitdds::offline::import {

namespace {

namespace hugadb = formats::hugadb;

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
  return text;
}

std::vector<signal::Vec3> resample_vectors(const std::vector<signal::Vec3>& input, double rate_in_hz,
                                           double rate_out_hz) {
  std::vector<signal::Vec3> output;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    std::vector<double> channel(input.size());
    for (std::size_t i = 0; i < input.size(); ++i) {
      channel[i] = input[i][axis];
    }
    const std::vector<double> resampled = resample_lanczos(channel, rate_in_hz, rate_out_hz);
    output.resize(resampled.size());
    for (std::size_t k = 0; k < resampled.size(); ++k) {
      output[k][axis] = resampled[k];
    }
  }
  return output;
}

// The source sample nearest to each output sample: labels are not interpolated.
std::vector<std::size_t> nearest_source_samples(std::size_t output_size, std::size_t input_size, double rate_in_hz,
                                                double rate_out_hz) {
  std::vector<std::size_t> nearest(output_size);
  for (std::size_t k = 0; k < output_size; ++k) {
    const auto i = static_cast<std::size_t>(std::lround(static_cast<double>(k) * rate_in_hz / rate_out_hz));
    nearest[k] = std::min(i, input_size - 1);
  }
  return nearest;
}

std::vector<std::size_t> to_sample_indices(const std::vector<double>& times_s, double rate_hz, std::size_t size) {
  std::vector<std::size_t> indices;
  for (const double t : times_s) {
    const long index = std::lround(t * rate_hz);
    if (index >= 0 && static_cast<std::size_t>(index) < size) {
      indices.push_back(static_cast<std::size_t>(index));
    }
  }
  return indices;
}

// Median liftoff position (% of the stride) over the kept strides of each
// gait mode (a stride whose mode changes inside counts for none).
std::array<double, 3> median_stance_percent(const labels::PhaseLabelling& labelled,
                                            const std::vector<formats::ModeLabel>& mode) {
  std::array<std::vector<double>, 3> stance;
  const auto& td = labelled.events.touchdowns;
  const auto& lo = labelled.events.liftoffs;
  for (std::size_t s = 0; s + 1 < td.size(); ++s) {
    if (std::isnan(labelled.phase_percent[td[s]]) || !formats::is_gait_mode(mode[td[s]]) ||
        mode[td[s + 1] - 1] != mode[td[s]]) {
      continue;
    }
    const auto liftoff = std::upper_bound(lo.begin(), lo.end(), td[s]);
    if (liftoff != lo.end() && *liftoff < td[s + 1]) {
      stance[static_cast<std::size_t>(mode[td[s]])].push_back(100.0 * static_cast<double>(*liftoff - td[s]) /
                                                              static_cast<double>(td[s + 1] - td[s]));
    }
  }
  std::array<double, 3> medians{};
  for (std::size_t m = 0; m < 3; ++m) {
    auto& v = stance[m];
    if (v.empty()) {
      medians[m] = std::nan("");
      continue;
    }
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    medians[m] = v[v.size() / 2];
  }
  return medians;
}

formats::Recording resampled_shank(const hugadb::File& file, const std::string& side, const hugadb::ShankData& shank,
                                   const HugadbImportOptions& options) {
  const double rate_in = hugadb::kSampleRateHz;
  const double rate_out = options.sample_rate_hz;
  formats::Recording recording;
  recording.metadata.device_id = "hugadb-" + side + "-shank";
  recording.metadata.side = side;
  char subject[16];
  std::snprintf(subject, sizeof subject, "hugadb-%02d", hugadb::subject_of(file.path));
  recording.metadata.subject = subject;
  recording.metadata.sample_rate_hz = rate_out;
  recording.metadata.source = file.path.filename().string() + " via gait-import (Lanczos-8 56.35 -> 200 Hz, " +
                              "phase from the " + side + " foot IMU)";
  recording.metadata.mounting = hugadb::shank_mounting();
  recording.acc_mps2 = resample_vectors(shank.acc_mps2, rate_in, rate_out);
  recording.gyro_radps = resample_vectors(shank.gyro_radps, rate_in, rate_out);
  const std::size_t n = recording.acc_mps2.size();
  for (std::size_t k = 0; k < n; ++k) {
    recording.time_s.push_back(static_cast<double>(k) / rate_out);
  }
  for (const std::size_t i : nearest_source_samples(n, shank.activity.size(), rate_in, rate_out)) {
    recording.mode.push_back(hugadb::mode_of(shank.activity[i]));
  }
  recording.slope_deg = labels::slope_labels_from_modes(recording.mode, options.stair_slope_deg);
  recording.phase_percent.assign(n, std::nan(""));
  return recording;
}

// Phase labels from the foot IMU's events, or why there are none.
void label_phase_from_foot(const hugadb::File& file, const std::string& side, const hugadb::CorruptionList& corrupt,
                           const HugadbImportOptions& options, formats::Recording& recording, HugadbImport& result) {
  const hugadb::SensorData foot = hugadb::sensor_data(file, side == "left" ? "lf" : "rf");
  result.foot_gyro_clipped_fraction = foot.gyro_clipped_fraction();
  if (hugadb::is_listed_corrupt(corrupt, file.path, side + "_foot")) {
    result.phase_note = "corrupted_gyro.tsv lists the " + side + "_foot gyroscope";
    return;
  }
  if (result.foot_gyro_clipped_fraction > options.max_gyro_clipped_fraction) {
    result.phase_note = "foot gyroscope at full scale: " + percent(result.foot_gyro_clipped_fraction) +
                        " of samples (amplified, not listed)";
    return;
  }
  std::vector<signal::Vec3> foot_gyro =
      resample_vectors(foot.gyro_radps, hugadb::kSampleRateHz, options.sample_rate_hz);
  foot_gyro.resize(recording.size());
  std::vector<double> shank_rate(recording.size());
  for (std::size_t k = 0; k < recording.size(); ++k) {
    shank_rate[k] = recording.gyro_radps[k][2];
  }
  const std::vector<double> foot_rate = labels::principal_axis_rate(foot_gyro, shank_rate);
  const labels::FootEvents events = labels::detect_foot_events(foot_rate, options.sample_rate_hz, options.foot_events);
  result.swings_detected = events.liftoff_s.size();
  labels::ContactEvents contact;
  contact.touchdowns = to_sample_indices(events.touchdown_s, options.sample_rate_hz, recording.size());
  contact.liftoffs = to_sample_indices(events.liftoff_s, options.sample_rate_hz, recording.size());
  result.strides = labels::label_strides(recording, contact, options.strides);
  result.median_stance_percent = median_stance_percent(result.strides, recording.mode);
  recording.phase_percent = result.strides.phase_percent;
  if (result.strides.strides_kept == 0) {
    result.phase_note = "no clean stride from the foot-IMU detector";
  }
}

}  // namespace

HugadbImport import_hugadb(const hugadb::File& file, const std::string& side, const hugadb::CorruptionList& corrupt,
                           const HugadbImportOptions& options) {
  HugadbImport result;
  const hugadb::ShankData shank = hugadb::shank_data(file, side);
  std::size_t walking = 0;
  std::size_t saturated = 0;
  for (std::size_t i = 0; i < shank.activity.size(); ++i) {
    if (formats::is_gait_mode(hugadb::mode_of(shank.activity[i]))) {
      ++walking;
      saturated += shank.acc_at_full_scale[i] ? 1U : 0U;
    }
  }
  result.walking_s = static_cast<double>(walking) / hugadb::kSampleRateHz;
  result.shank_gyro_clipped_fraction = shank.gyro_clipped_fraction;
  result.shank_acc_saturated_fraction =
      walking == 0 ? 0.0 : static_cast<double>(saturated) / static_cast<double>(walking);
  if (walking == 0) {
    result.excluded_because = "no walking, stair ascent or descent";
    return result;
  }
  if (hugadb::is_listed_corrupt(corrupt, file.path, side + "_shank")) {
    result.excluded_because = "corrupted_gyro.tsv lists the " + side + "_shank gyroscope";
    return result;
  }
  if (shank.gyro_clipped_fraction > options.max_gyro_clipped_fraction) {
    result.excluded_because = "shank gyroscope at full scale: " + percent(shank.gyro_clipped_fraction) +
                              " of samples (amplified, not listed)";
    return result;
  }
  if (result.shank_acc_saturated_fraction > options.max_acc_saturated_fraction) {
    result.excluded_because = "shank accelerometer saturated (2 g): " + percent(result.shank_acc_saturated_fraction) +
                              " of the walking samples";
    return result;
  }

  formats::Recording recording = resampled_shank(file, side, shank, options);
  const std::vector<bool> near_change =
      training::near_mode_change(recording.mode, options.normalization_margin_samples);
  std::size_t normalizing = 0;
  for (std::size_t k = 0; k < recording.size(); ++k) {
    normalizing += recording.mode[k] == formats::ModeLabel::LevelWalking && !near_change[k] ? 1U : 0U;
  }
  result.level_walking_for_normalization_s = static_cast<double>(normalizing) / options.sample_rate_hz;
  if (result.level_walking_for_normalization_s < options.min_level_walking_s) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "too little level walking for the normalisation: %.1f s away from mode changes, needs %.1f s",
                  result.level_walking_for_normalization_s, options.min_level_walking_s);
    result.excluded_because = text;
    return result;
  }
  label_phase_from_foot(file, side, corrupt, options, recording, result);
  recording.validate();
  result.recording = std::move(recording);
  return result;
}

}  // namespace gaitdds::offline::import

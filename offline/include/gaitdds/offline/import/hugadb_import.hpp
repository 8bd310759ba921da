#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gaitdds/offline/formats/hugadb.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/labels/foot_imu_events.hpp"
#include "gaitdds/offline/labels/force_labels.hpp"
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::import {

// One HuGaDB file and leg → a labelled 200 Hz recording of that shank
// (docs/real-data.md): shank channels in the project's frame, resampled with
// Lanczos-8; mode labels from `act` (walking LW, going_up SA, going_down SD,
// everything else NW); gait phase from the same-side foot IMU's events
// (0 % touchdown, 63 % liftoff); slope labels 0 / +nominal / −nominal, since
// HuGaDB has no stair geometry only their sign is real.
struct HugadbImportOptions {
  double sample_rate_hz = 200.0;
  double stair_slope_deg = 30.0;  // nominal: a 0.17 m rise on a 0.29 m going
  // A shank whose gyroscope clips on more samples than this is excluded (×10 amplified).
  double max_gyro_clipped_fraction = formats::hugadb::kMaxGyroClippedFraction;
  // A shank whose ±2 g accelerometer saturates on more of its walking samples than this is excluded.
  double max_acc_saturated_fraction = 0.10;
  // Per-recording normalisation needs this much level walking, this far from a mode change.
  double min_level_walking_s = 5.0;
  std::size_t normalization_margin_samples = 50;
  labels::FootEventOptions foot_events;
  // Healthy stance is about 60 % of the stride on level ground and stairs; the
  // detector's stair strides outside 50–75 % are its mistakes (docs/real-data.md).
  labels::StrideCleaning strides{63.0, 0.6, 2.0, 1.0, 0.1, 50.0, 75.0};
};

inline constexpr double kUnmeasured = std::numeric_limits<double>::quiet_NaN();

struct HugadbImport {
  std::optional<formats::Recording> recording;  // empty if excluded
  std::string excluded_because;                 // one line; empty if imported
  std::string phase_note;                       // why there are no phase labels; empty if there are
  double walking_s = 0.0;                       // LW + SA + SD at the source rate
  double level_walking_for_normalization_s = 0.0;
  double shank_gyro_clipped_fraction = 0.0;
  double shank_acc_saturated_fraction = 0.0;  // of the walking samples
  double foot_gyro_clipped_fraction = 0.0;
  std::size_t swings_detected = 0;
  labels::PhaseLabelling strides;  // phase labels at the output rate and stride counts
  // Measured liftoff position (% of the stride) in the kept strides of LW, SA, SD; NaN if none.
  std::array<double, 3> median_stance_percent{kUnmeasured, kUnmeasured, kUnmeasured};
};

// side: "left" or "right". Throws formats::RecordingError for an unreadable file
// (missing column, bad activity id); an unusable channel is an exclusion.
[[nodiscard]] HugadbImport import_hugadb(const formats::hugadb::File& file, const std::string& side,
                                         const formats::hugadb::CorruptionList& corrupt,
                                         const HugadbImportOptions& options = {});

}  // namespace gaitdds::offline::import

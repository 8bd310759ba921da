#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::labels {

// Gait phase between gait events (paper II.C.3, III.B.1-2): 0 % at
// touchdown, 63 % at liftoff, 100 % at the next touchdown, linear in
// between; strides are cleaned by three criteria.
struct StrideCleaning {
  double liftoff_phase_percent = 63.0;
  // Remove strides shorter or longer than these ...
  double min_stride_s = 0.8;
  double max_stride_s = 1.4;
  // ... whose largest sagittal angular rate stays below this (standing, turning on the spot) ...
  double min_peak_angular_rate_degps = 1.0;
  // ... or whose long-axis acceleration never departs from its stride mean by more than this.
  double min_peak_vertical_acceleration_mps2 = 0.1;
  // Events that are estimates (a foot IMU, not force sensors) can be wrong:
  // a stride whose liftoff lies outside this share of it is removed.
  double min_stance_percent = 0.0;
  double max_stance_percent = 100.0;
};

// The paper's labelling from foot force sensors: F_sum = heel + ball + toe;
// touchdown where F_sum rises through a per-leg threshold, liftoff where it
// falls through it.
struct ForceLabelOptions : StrideCleaning {
  // F_sum threshold in the sensors' units. Unset: automatic, from the noise
  // level in swing (see automatic_threshold).
  std::optional<double> threshold;
  // A contact or a swing shorter than this is chatter around the threshold and
  // is merged into its neighbours.
  double min_phase_duration_s = 0.05;
};

// Noise floor + 5 noise standard deviations, at least 5 % of the way from
// the floor to the loaded level: the floor and its spread are the median and
// the median absolute deviation of the lowest 20 % of F_sum (the swing
// phases), the loaded level is the 95th percentile. NaN samples are ignored.
[[nodiscard]] double automatic_threshold(std::span<const double> force_sum);

struct ContactEvents {
  double threshold = 0.0;
  std::vector<std::size_t> touchdowns;  // sample indices
  std::vector<std::size_t> liftoffs;
};

[[nodiscard]] ContactEvents detect_contact_events(std::span<const double> force_sum, double sample_rate_hz,
                                                  const ForceLabelOptions& options);

struct PhaseLabelling {
  std::vector<double> phase_percent;  // per sample, NaN outside kept strides
  ContactEvents events;
  std::size_t strides_kept = 0;
  std::size_t removed_too_short = 0;
  std::size_t removed_too_long = 0;
  std::size_t removed_no_rotation = 0;
  std::size_t removed_no_acceleration = 0;
  std::size_t removed_implausible_stance = 0;
};

// Phase labels of the recording from gait events (sample indices, ascending):
// each touchdown to the next one with a liftoff in between is a stride.
[[nodiscard]] PhaseLabelling label_strides(const formats::Recording& recording, const ContactEvents& events,
                                           const StrideCleaning& cleaning);

// Throws std::invalid_argument if the recording has no foot force sensors.
[[nodiscard]] PhaseLabelling label_gait_phase(const formats::Recording& recording, const ForceLabelOptions& options);

// Slope labels from mode labels (paper III.B): 0 for LW, +slope for SA,
// −slope for SD, NaN otherwise.
[[nodiscard]] std::vector<double> slope_labels_from_modes(const std::vector<formats::ModeLabel>& modes,
                                                          double stair_slope_deg);

// Mode labels from the hand-held button: each press holds until the next one;
// unlabelled before the first press.
[[nodiscard]] std::vector<formats::ModeLabel> mode_labels_from_button(const std::vector<formats::ModeLabel>& button);

}  // namespace gaitdds::offline::labels

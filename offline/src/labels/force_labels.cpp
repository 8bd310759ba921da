#include "gaitdds/offline/labels/force_labels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace gaitdds::offline::labels {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median_of(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

double automatic_threshold(std::span<const double> force_sum) {
  std::vector<double> finite;
  for (const double f : force_sum) {
    if (std::isfinite(f)) {
      finite.push_back(f);
    }
  }
  if (finite.size() < 10) {
    throw std::invalid_argument("force labelling: fewer than 10 valid F_sum samples");
  }
  std::sort(finite.begin(), finite.end());
  const std::vector<double> lowest(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(finite.size() / 5));
  const double floor = median_of(lowest);
  std::vector<double> deviations;
  for (const double f : lowest) {
    deviations.push_back(std::abs(f - floor));
  }
  const double noise_std = 1.4826 * median_of(deviations);  // MAD → σ for Gaussian noise
  const double loaded = finite[finite.size() * 95 / 100];
  return floor + std::max(5.0 * noise_std, 0.05 * (loaded - floor));
}

ContactEvents detect_contact_events(std::span<const double> force_sum, double sample_rate_hz,
                                    const ForceLabelOptions& options) {
  ContactEvents events;
  events.threshold = options.threshold ? *options.threshold : automatic_threshold(force_sum);
  const auto min_samples = static_cast<std::size_t>(std::ceil(options.min_phase_duration_s * sample_rate_hz));

  // Runs of contact (F_sum above threshold) and swing; NaN keeps the previous state.
  struct Run {
    bool contact;
    std::size_t start;
  };
  std::vector<Run> runs;
  bool contact = false;
  for (std::size_t i = 0; i < force_sum.size(); ++i) {
    const bool now = std::isfinite(force_sum[i]) ? force_sum[i] > events.threshold : contact;
    if (runs.empty() || now != contact) {
      runs.push_back({now, i});
      contact = now;
    }
  }
  // Merge runs shorter than the minimum into the previous run (chatter).
  std::vector<Run> merged;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::size_t end = r + 1 < runs.size() ? runs[r + 1].start : force_sum.size();
    const bool too_short = end - runs[r].start < min_samples && !merged.empty();
    if (too_short) {
      continue;  // absorbed by the previous run
    }
    if (!merged.empty() && merged.back().contact == runs[r].contact) {
      continue;  // the short run in between was absorbed: still the same state
    }
    merged.push_back(runs[r]);
  }
  for (std::size_t r = 1; r < merged.size(); ++r) {
    (merged[r].contact ? events.touchdowns : events.liftoffs).push_back(merged[r].start);
  }
  return events;
}

PhaseLabelling label_gait_phase(const formats::Recording& recording, const ForceLabelOptions& options) {
  if (!recording.has_contact()) {
    throw std::invalid_argument("force labelling: recording of subject " + recording.metadata.subject +
                                " has no heel_force, ball_force, toe_force columns");
  }
  const std::size_t n = recording.size();
  std::vector<double> force_sum(n);
  for (std::size_t i = 0; i < n; ++i) {
    force_sum[i] = recording.heel_force[i] + recording.ball_force[i] + recording.toe_force[i];
  }
  return label_strides(recording, detect_contact_events(force_sum, recording.metadata.sample_rate_hz, options),
                       options);
}

PhaseLabelling label_strides(const formats::Recording& recording, const ContactEvents& events,
                             const StrideCleaning& cleaning) {
  PhaseLabelling result;
  result.phase_percent.assign(recording.size(), kNaN);
  result.events = events;
  const auto& touchdowns = result.events.touchdowns;
  const auto& liftoffs = result.events.liftoffs;
  const double rate_threshold_radps = cleaning.min_peak_angular_rate_degps * std::numbers::pi / 180.0;
  const double lo_phase = cleaning.liftoff_phase_percent;

  std::size_t next_liftoff = 0;
  for (std::size_t s = 0; s + 1 < touchdowns.size(); ++s) {
    const std::size_t start = touchdowns[s];
    const std::size_t end = std::min(touchdowns[s + 1], recording.size());
    while (next_liftoff < liftoffs.size() && liftoffs[next_liftoff] <= start) {
      ++next_liftoff;
    }
    if (next_liftoff >= liftoffs.size() || liftoffs[next_liftoff] >= end) {
      continue;  // no liftoff inside: not a stride
    }
    const std::size_t liftoff = liftoffs[next_liftoff];
    const double duration_s = static_cast<double>(end - start) / recording.metadata.sample_rate_hz;
    if (duration_s < cleaning.min_stride_s) {
      ++result.removed_too_short;
      continue;
    }
    if (duration_s > cleaning.max_stride_s) {
      ++result.removed_too_long;
      continue;
    }
    double peak_rate = 0.0;
    double mean_long = 0.0;
    for (std::size_t i = start; i < end; ++i) {
      peak_rate = std::max(peak_rate, std::abs(recording.gyro_radps[i][2]));
      mean_long += recording.acc_mps2[i][1];
    }
    mean_long /= static_cast<double>(end - start);
    double peak_acc = 0.0;
    for (std::size_t i = start; i < end; ++i) {
      peak_acc = std::max(peak_acc, std::abs(recording.acc_mps2[i][1] - mean_long));
    }
    if (!(peak_rate >= rate_threshold_radps)) {
      ++result.removed_no_rotation;
      continue;
    }
    if (!(peak_acc >= cleaning.min_peak_vertical_acceleration_mps2)) {
      ++result.removed_no_acceleration;
      continue;
    }
    const double stance_percent = 100.0 * static_cast<double>(liftoff - start) / static_cast<double>(end - start);
    if (stance_percent < cleaning.min_stance_percent || stance_percent > cleaning.max_stance_percent) {
      ++result.removed_implausible_stance;
      continue;
    }
    for (std::size_t i = start; i < liftoff; ++i) {
      result.phase_percent[i] = lo_phase * static_cast<double>(i - start) / static_cast<double>(liftoff - start);
    }
    for (std::size_t i = liftoff; i < end; ++i) {
      result.phase_percent[i] =
          lo_phase + (100.0 - lo_phase) * static_cast<double>(i - liftoff) / static_cast<double>(end - liftoff);
    }
    ++result.strides_kept;
  }
  return result;
}

std::vector<double> slope_labels_from_modes(const std::vector<formats::ModeLabel>& modes, double stair_slope_deg) {
  std::vector<double> slopes(modes.size(), kNaN);
  for (std::size_t i = 0; i < modes.size(); ++i) {
    switch (modes[i]) {
      case formats::ModeLabel::LevelWalking:
        slopes[i] = 0.0;
        break;
      case formats::ModeLabel::StairAscent:
        slopes[i] = stair_slope_deg;
        break;
      case formats::ModeLabel::StairDescent:
        slopes[i] = -stair_slope_deg;
        break;
      default:
        break;
    }
  }
  return slopes;
}

std::vector<formats::ModeLabel> mode_labels_from_button(const std::vector<formats::ModeLabel>& button) {
  std::vector<formats::ModeLabel> modes(button.size(), formats::ModeLabel::Unlabelled);
  formats::ModeLabel held = formats::ModeLabel::Unlabelled;
  for (std::size_t i = 0; i < button.size(); ++i) {
    if (button[i] != formats::ModeLabel::Unlabelled) {
      held = button[i];
    }
    modes[i] = held;
  }
  return modes;
}

}  // namespace gaitdds::offline::labels

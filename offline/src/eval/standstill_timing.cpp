#include "gaitdds/offline/eval/standstill_timing.hpp"

#include <cmath>
#include <optional>

#include "gaitdds/offline/training/dataset.hpp"

namespace gaitdds::offline::eval {
namespace {

// The leg is at rest once its sagittal rate stays below this for a second:
// standing sway stays far below it, every stride's swing far above.
constexpr double kRestRateRadps = 0.6;

struct Stretch {
  std::size_t begin = 0, end = 0;
};

// Stretches labelled not walking that follow walking.
std::vector<Stretch> not_walking_after_walking(const std::vector<formats::ModeLabel>& mode, std::size_t min_samples) {
  std::vector<Stretch> found;
  for (std::size_t i = 1; i < mode.size(); ++i) {
    if (mode[i] != formats::ModeLabel::NotWalking || !formats::is_gait_mode(mode[i - 1])) {
      continue;
    }
    std::size_t end = i;
    while (end < mode.size() && mode[end] == formats::ModeLabel::NotWalking) {
      ++end;
    }
    if (end - i >= min_samples) {
      found.push_back({i, end});
    }
  }
  return found;
}

// The first sample of the stop after which the rate stays below the
// threshold for `quiet_samples`; none if the leg never rests that long.
std::optional<std::size_t> rest_onset(const formats::Recording& r, const Stretch& stop, double threshold_radps,
                                      std::size_t quiet_samples) {
  std::size_t quiet = 0;
  for (std::size_t i = stop.begin; i < stop.end; ++i) {
    quiet = std::abs(r.gyro_radps[i][2]) < threshold_radps ? quiet + 1 : 0;
    if (quiet == quiet_samples) {
      return i + 1 - quiet_samples;
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<Stop> stops(const formats::Recording& recording) {
  const auto one_second = static_cast<std::size_t>(std::lround(recording.metadata.sample_rate_hz));
  std::vector<Stop> found;
  for (const Stretch& stretch : not_walking_after_walking(recording.mode, one_second)) {
    if (const std::optional<std::size_t> rest = rest_onset(recording, stretch, kRestRateRadps, one_second)) {
      found.push_back({stretch.begin, stretch.end, *rest});
    }
  }
  return found;
}

void StandstillTiming::merge(const StandstillTiming& other) {
  stop_lags_s.insert(stop_lags_s.end(), other.stop_lags_s.begin(), other.stop_lags_s.end());
  stops_never_detected += other.stops_never_detected;
  walking_samples += other.walking_samples;
  walking_called_standing += other.walking_called_standing;
  walking_swinging_backwards += other.walking_swinging_backwards;
  walking_quiet_runs_s.insert(walking_quiet_runs_s.end(), other.walking_quiet_runs_s.begin(),
                              other.walking_quiet_runs_s.end());
}

StandstillTiming standstill_timing(const formats::Recording& recording, const online::StandstillConfig& config,
                                   std::size_t margin_samples) {
  const double rate_hz = recording.metadata.sample_rate_hz;
  online::StandstillDetector detector(config, rate_hz);
  online::SwingDirectionCheck swing({}, rate_hz);
  std::vector<bool> standing(recording.size()), backwards(recording.size());
  for (std::size_t i = 0; i < recording.size(); ++i) {
    standing[i] = detector.step(recording.gyro_radps[i][2]);
    swing.step(recording.gyro_radps[i][2]);
    backwards[i] = swing.verdict() == online::SwingDirectionCheck::Verdict::Backward;
  }
  StandstillTiming timing;
  const std::vector<bool> near = training::near_mode_change(recording.mode, margin_samples);
  std::size_t quiet_run = 0;
  for (std::size_t i = 0; i < recording.size(); ++i) {
    const bool steady_walking = formats::is_gait_mode(recording.mode[i]) && !near[i];
    if (steady_walking) {
      ++timing.walking_samples;
      timing.walking_called_standing += standing[i] ? 1U : 0U;
      timing.walking_swinging_backwards += backwards[i] ? 1U : 0U;
    }
    const bool quiet = std::abs(recording.gyro_radps[i][2]) < config.gyro_threshold_radps;
    if (steady_walking && quiet) {
      ++quiet_run;
    } else if (quiet_run > 0) {
      if (steady_walking) {  // a run cut by the end of steady walking is not a stance's
        timing.walking_quiet_runs_s.push_back(static_cast<double>(quiet_run) / rate_hz);
      }
      quiet_run = 0;
    }
  }
  for (const Stop& stop : stops(recording)) {
    std::size_t detected = stop.begin;
    while (detected < stop.end && !standing[detected]) {
      ++detected;
    }
    if (detected == stop.end) {
      ++timing.stops_never_detected;
    } else {
      timing.stop_lags_s.push_back((static_cast<double>(detected) - static_cast<double>(stop.rest_onset)) / rate_hz);
    }
  }
  return timing;
}

}  // namespace gaitdds::offline::eval

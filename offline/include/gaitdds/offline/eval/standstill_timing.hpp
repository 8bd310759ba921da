#pragma once

#include <cstddef>
#include <vector>

#include "gaitdds/core/online/standstill_detector.hpp"
#include "gaitdds/core/online/swing_direction_check.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::eval {

// How the standstill detector (the services' NOT_WALKING) behaves on a
// labelled recording: how long after the leg comes to rest it still lets
// walking answers through, and how many walking samples it calls standing;
// and how many the swing-direction check takes for a wrong mounting.
struct StandstillTiming {
  // Per stop (walking followed by at least 1 s labelled not walking in which
  // the leg comes to rest): seconds from the rest onset to the detector
  // saying standing. The rest onset is the first sample after which the
  // sagittal rate stays below 0.6 rad/s for 1 s: the end of the last stride.
  std::vector<double> stop_lags_s;
  std::size_t stops_never_detected = 0;  // stops at which it never said standing
  std::size_t walking_samples = 0;       // labelled LW, SA or SD, beyond the margin from a mode change
  std::size_t walking_called_standing = 0;
  // The swing-direction check (a wrong mounting) on the same samples.
  std::size_t walking_swinging_backwards = 0;
  // Every run of samples with the rate below the detector's threshold
  // within steady walking (the quiet part of a stance), in seconds.
  std::vector<double> walking_quiet_runs_s;

  void merge(const StandstillTiming& other);
};

// A stop of a labelled recording: walking, then at least 1 s labelled not
// walking in which the leg comes to rest. Sample indices.
struct Stop {
  std::size_t begin = 0, end = 0;  // the not-walking stretch [begin, end)
  std::size_t rest_onset = 0;      // the end of the last stride, as above
};
[[nodiscard]] std::vector<Stop> stops(const formats::Recording& recording);

[[nodiscard]] StandstillTiming standstill_timing(const formats::Recording& recording,
                                                 const online::StandstillConfig& config, std::size_t margin_samples);

}  // namespace gaitdds::offline::eval

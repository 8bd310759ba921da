#pragma once

#include <span>
#include <vector>

#include "gaitdds/core/signal/mounting.hpp"
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::labels {

// Liftoff (toe-off) and touchdown (heel strike) from the sagittal angular
// rate of an IMU on the foot (positive = the toes swinging forward/up), for
// recordings without foot force sensors (HuGaDB). docs/labelling.md#foot-imu.
//
//  swing:     a run of rate > swing_rate_radps lasting ≥ min_swing_s (runs
//             closer than merge_gap_s are one swing);
//  liftoff:   before each swing the foot rolls off the toes — a deep negative
//             rate minimum within toe_off_search_s; liftoff is where the rate
//             has risen back to half that minimum;
//  touchdown: once the swing has lasted min_swing_s, where the rate first
//             falls through heel_strike_level_radps as the heel lands.
// Both then move by a constant offset fitted on IPOL subjects 1–6 (median
// signed error against their hand-checked events) and validated on 7–12.
struct FootEventOptions {
  double swing_rate_radps = 0.6;
  double min_swing_s = 0.15;
  double merge_gap_s = 0.08;
  double toe_off_search_s = 0.3;
  double heel_strike_level_radps = -1.0;
  double heel_strike_search_s = 0.2;
  double liftoff_offset_s = -0.010;
  double touchdown_offset_s = 0.015;
  double flat_landing_offset_s = 0.0;
};

struct FootEvents {
  std::vector<double> liftoff_s;    // one per swing, in time order
  std::vector<double> touchdown_s;  // the touchdown that ends the same swing
};

// Samples are at sample_rate_hz from t = 0; NaN samples are not allowed
// (interpolate lost packets first). Times are interpolated between samples.
[[nodiscard]] FootEvents detect_foot_events(std::span<const double> sagittal_rate_radps, double sample_rate_hz,
                                            const FootEventOptions& options = {});

// The foot's sagittal angular rate from a sensor whose axes sit at an unknown
// angle on the foot (HuGaDB): walking turns the foot mostly about its
// medio-lateral axis, so that is the principal axis of the angular velocity
// (largest eigenvector of its second-moment matrix). Its sign is chosen so the
// rate rises with `reference_radps` — the same leg's shank sagittal rate, which
// is positive when the leg swings forward, as is the foot's in swing.
// Throws std::invalid_argument if the lengths differ or there are no samples.
[[nodiscard]] std::vector<double> principal_axis_rate(std::span<const signal::Vec3> gyro_radps,
                                                      std::span<const double> reference_radps);

// Matching detected events to reference events: each reference event takes
// the nearest unused detection within tolerance_s.
struct EventMatch {
  std::vector<double> errors_s;                // detected − reference, per matched reference event
  std::size_t missed = 0;                      // reference events with no detection
  std::size_t extra = 0;                       // detections matched to nothing
  std::vector<std::size_t> missed_references;  // their indices into reference_s
  std::vector<std::size_t> extra_detections;   // their indices into detected_s
};
[[nodiscard]] EventMatch match_events(std::span<const double> reference_s, std::span<const double> detected_s,
                                      double tolerance_s);

}  // namespace gaitdds::offline::labels

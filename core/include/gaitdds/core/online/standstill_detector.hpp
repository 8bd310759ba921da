#pragma once

#include <cstddef>

namespace gaitdds::core::online {

struct StandstillConfig {
  // The shank swings at 3–6 rad/s in every gait the networks know and never
  // rests for long while walking; standing sway stays far below 0.6 rad/s.
  double gyro_threshold_radps = 0.6;
  double quiet_duration_s = 0.6;  // longer than the slowest stance's quiet part
};

// "Not walking" from the signal itself: the sagittal angular rate stayed
// below a threshold for a whole quiet duration. One instance per device.
class StandstillDetector {
 public:
  StandstillDetector(const StandstillConfig& config, double sample_rate_hz);

  // Returns true while the device is standing still (or shuffling).
  bool step(double gyro_ml_radps);
  void reset() { quiet_samples_ = 0; }
  [[nodiscard]] bool standing() const { return quiet_samples_ >= quiet_samples_needed_; }

 private:
  double threshold_radps_;
  std::size_t quiet_samples_needed_;
  std::size_t quiet_samples_ = 0;
};

}  // namespace gaitdds::core::online

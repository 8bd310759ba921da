#pragma once

#include <cstddef>

namespace gaitdds::core::online {

struct StandstillConfig {
  // The shank swings at 3–6 rad/s in every gait the networks know; standing
  // sway stays far below 0.6 rad/s.
  double gyro_threshold_radps = 0.6;
  // A stance has a quiet part too, longer the slower the gait. Standing is
  // declared once the rate has stayed below the threshold for
  // pause_factor × the longest pause of this walker's recent stances
  // (pauses forgotten with pause_memory_s), but never sooner than
  // min_quiet_s nor later than quiet_duration_s.
  double min_quiet_s = 0.2;
  double quiet_duration_s = 0.6;
  double pause_factor = 1.5;
  double pause_memory_s = 4.0;

  // Throws std::invalid_argument naming the setting that is not sane.
  void validate() const;
};

// "Not walking" from the signal itself: the sagittal angular rate stayed
// below a threshold for longer than the walker's own stance pauses. One
// instance per device; no allocation, O(1) per sample.
class StandstillDetector {
 public:
  StandstillDetector(const StandstillConfig& config, double sample_rate_hz);

  // Returns true while the device is standing still (or shuffling).
  bool step(double gyro_ml_radps);
  void reset();
  [[nodiscard]] bool standing() const { return standing_; }
  // How long a quiet stretch must be now to count as standing, in samples.
  [[nodiscard]] double quiet_samples_needed() const;

 private:
  double threshold_radps_;
  double min_quiet_samples_, max_quiet_samples_;
  double pause_factor_;
  double pause_decay_per_sample_;
  double recent_pause_samples_ = 0.0;  // longest recent stance pause, fading
  std::size_t quiet_samples_ = 0;
  bool standing_ = false;
};

}  // namespace gaitdds::core::online

#pragma once

#include <cstddef>

namespace gaitdds::core::online {

struct SwingDirectionConfig {
  double moving_threshold_radps = 0.6;  // samples below it (standing, quiet stance) say nothing
  double memory_s = 10.0;               // of movement: older swings fade out
  double min_moving_s = 1.0;            // of movement before there is a verdict (about two strides)

  // Throws std::invalid_argument naming the setting that is not sane.
  void validate() const;
};

// Whether the sensor sees the swing forward. In every gait the networks
// know the shank's fastest rotation is the swing's, forward (+ sagittal
// rate), and the slower stance rotation goes the other way, so the rate's
// third moment over a few strides is positive. A sensor turned about the
// shank's long axis, or a `mounting` that says otherwise than it sits, sees
// the gait mirrored: the networks' answers are then wrong while they look
// confident. No allocation, O(1) per sample; a restart of the window keeps
// it (the mounting does not change with a gap).
class SwingDirectionCheck {
 public:
  enum class Verdict { Unknown, Forward, Backward };

  SwingDirectionCheck(const SwingDirectionConfig& config, double sample_rate_hz);

  void step(double gyro_ml_radps);
  [[nodiscard]] Verdict verdict() const;

 private:
  double moving_threshold_radps_;
  double keep_;  // weight of the past per moving sample
  std::size_t min_moving_samples_;
  std::size_t moving_samples_ = 0;
  double third_moment_ = 0.0;  // of the moving samples' rate, (rad/s)³, fading
};

}  // namespace gaitdds::core::online

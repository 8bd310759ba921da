#pragma once

#include <cstdint>
#include <optional>

namespace gaitdds::sensor_bridge {

// Which IMU sample a mode-button press refers to (ModeLabel.seq): the MCU
// sends presses with their own counter and its clock, not a sample number,
// so the press goes to the device's latest IMU sample moved by the time
// between the two, in whole sample periods (a press made a little before
// that sample, or after it, lands on the sample of its moment).
class PressPlacement {
 public:
  explicit PressPlacement(double sample_rate_hz) : period_us_(1e6 / sample_rate_hz) {}

  void imu_sample(std::uint32_t seq, std::uint64_t mcu_time_us) { latest_ = Sample{seq, mcu_time_us}; }
  // After an MCU restart the old samples say nothing about the new clock.
  void restart() { latest_.reset(); }

  // Without any sample yet: nothing (the press cannot be placed).
  [[nodiscard]] std::optional<std::uint32_t> sample_of_press(std::uint64_t press_time_us) const;

 private:
  struct Sample {
    std::uint32_t seq;
    std::uint64_t mcu_time_us;
  };
  double period_us_;
  std::optional<Sample> latest_;
};

}  // namespace gaitdds::sensor_bridge

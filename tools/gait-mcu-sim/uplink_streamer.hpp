#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <random>

#include "gaitdds/core/signal/mounting.hpp"
#include "gaitdds/mcu_link/byte_link.hpp"
#include "gaitdds/mcu_link/frame_codec.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "options.hpp"

namespace gaitdds::mcu_sim {

// Sends a walk sample by sample as MCU frames (IMU, foot force, mode button)
// with the faults the options ask for, and logs every IMU frame.
class UplinkStreamer {
 public:
  // Throws std::invalid_argument for a bad --mounting, std::runtime_error for
  // an uplink log it cannot write.
  UplinkStreamer(const Options& o, mcu_link::ByteLink& link, const offline::formats::Recording& walk,
                 mcu_link::FrameEncoder encoder);

  // The frames for sample i, with any fault due for it.
  void send_sample(std::size_t i);

  [[nodiscard]] std::uint64_t sent() const { return sent_; }
  [[nodiscard]] std::uint64_t refused() const { return refused_; }
  [[nodiscard]] std::uint64_t side_frames_refused() const { return side_frames_refused_; }

 private:
  [[nodiscard]] mcu_link::ImuSampleMessage imu_frame(std::size_t i) const;
  // 0 not sent (dropped or refused), 1 sent, 2 sent corrupted.
  int send_imu(std::size_t i, const mcu_link::ImuSampleMessage& imu);
  void send_side_channels(std::size_t i, std::uint32_t seq, std::uint64_t time_us);
  void send_side_frame(const std::vector<std::uint8_t>& frame);
  void inject_garbage();
  void log_frame(const mcu_link::ImuSampleMessage& imu, int sent, std::int64_t sent_at_ns);

  const Options& o_;
  mcu_link::ByteLink& link_;
  const offline::formats::Recording& walk_;
  mcu_link::FrameEncoder encoder_;
  core::signal::MountingConfig mounting_;
  std::mt19937 rng_;
  std::ofstream log_;
  std::uint64_t sent_ = 0;
  std::uint64_t refused_ = 0;
  std::uint64_t side_frames_refused_ = 0;
  std::uint32_t presses_ = 0;
};

}  // namespace gaitdds::mcu_sim

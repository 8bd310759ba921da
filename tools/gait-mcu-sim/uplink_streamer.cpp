#include "uplink_streamer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "downlink_monitor.hpp"

namespace gaitdds::mcu_sim {
namespace {

core::signal::MountingConfig parse_mounting(const std::string& text) {
  const auto first = text.find(',');
  const auto second = text.find(',', first + 1);
  if (first == std::string::npos || second == std::string::npos) {
    throw std::invalid_argument("--mounting must be anterior,proximal,right sensor axes, e.g. +x,+y,+z");
  }
  return core::signal::MountingConfig::from_text(text.substr(0, first), text.substr(first + 1, second - first - 1),
                                                 text.substr(second + 1));
}

std::uint16_t force_counts(double value) {
  return static_cast<std::uint16_t>(std::clamp(std::isfinite(value) ? std::round(value) : 0.0, 0.0, 65535.0));
}

bool is_due(unsigned every, std::size_t i) { return every > 0 && (i + 1) % every == 0; }

}  // namespace

UplinkStreamer::UplinkStreamer(const Options& o, mcu_link::ByteLink& link, const offline::formats::Recording& walk,
                               mcu_link::FrameEncoder encoder)
    : o_(o),
      link_(link),
      walk_(walk),
      encoder_(std::move(encoder)),
      mounting_(parse_mounting(o.mounting)),
      rng_(o.seed) {
  if (!o.uplink_log.empty()) {
    log_.open(o.uplink_log, std::ios::trunc);
    if (!log_) {
      throw std::runtime_error(o.uplink_log + ": cannot write the uplink log");
    }
    log_ << "seq,mcu_time_us,acc0,acc1,acc2,gyro0,gyro1,gyro2,sent,send_monotonic_ns\n";
  }
}

void UplinkStreamer::send_sample(std::size_t i) {
  const mcu_link::ImuSampleMessage imu = imu_frame(i);
  int sent = 0;
  std::int64_t sent_at_ns = 0;
  if (!is_due(o_.drop_every, i)) {
    sent = send_imu(i, imu);
    sent_at_ns = monotonic_ns();
  }
  send_side_channels(i, imu.seq, imu.mcu_time_us);
  if (log_.is_open()) {
    log_frame(imu, sent, sent_at_ns);
  }
  mcu_link::ImuSampleMessage other = imu;
  for (int k = 1; k < o_.devices; ++k) {
    other.device_index = static_cast<std::uint8_t>(o_.device_index + k);
    if (link_.write(encoder_.encode(other)) == mcu_link::WriteResult::NotSent) {
      ++refused_;
    } else {
      ++sent_;
    }
  }
}

mcu_link::ImuSampleMessage UplinkStreamer::imu_frame(std::size_t i) const {
  mcu_link::ImuSampleMessage imu;
  imu.device_index = static_cast<std::uint8_t>(o_.device_index);
  imu.seq = o_.first_seq + static_cast<std::uint32_t>(i);
  imu.mcu_time_us = static_cast<std::uint64_t>(std::llround(walk_.time_s[i] * 1e6));
  imu.acc_counts = mcu_link::acc_to_counts(walk_.acc_mps2[i], o_.ranges, mounting_);
  imu.gyro_counts = mcu_link::gyro_to_counts(walk_.gyro_radps[i], o_.ranges, mounting_);
  return imu;
}

int UplinkStreamer::send_imu(std::size_t i, const mcu_link::ImuSampleMessage& imu) {
  std::vector<std::uint8_t> frame = encoder_.encode(imu);
  if (is_due(o_.garbage_every, i)) {
    inject_garbage();
  }
  const bool corrupt = is_due(o_.corrupt_every, i);
  if (corrupt) {
    frame[frame.size() / 2] ^= 0x5A;  // the bridge must reject it: CRC, or COBS if this made a 0x00
  }
  if (link_.write(frame) == mcu_link::WriteResult::NotSent) {
    ++refused_;
    return 0;
  }
  if (is_due(o_.replay_every, i)) {
    (void)link_.write(frame);  // the same bytes again: the bridge must not take them twice
  }
  if (corrupt) {
    return 2;
  }
  ++sent_;
  return 1;
}

void UplinkStreamer::send_side_channels(std::size_t i, std::uint32_t seq, std::uint64_t time_us) {
  if (walk_.has_contact()) {
    mcu_link::FootForceMessage force;
    force.device_index = static_cast<std::uint8_t>(o_.device_index);
    force.seq = seq;
    force.mcu_time_us = time_us;
    force.force_counts = {force_counts(walk_.heel_force[i]), force_counts(walk_.ball_force[i]),
                          force_counts(walk_.toe_force[i])};
    send_side_frame(encoder_.encode(force));
  }
  if (!walk_.button.empty() && offline::formats::is_gait_mode(walk_.button[i])) {
    mcu_link::ModeButtonMessage press;
    press.device_index = static_cast<std::uint8_t>(o_.device_index);
    press.mode = static_cast<std::uint8_t>(walk_.button[i]);
    press.press_seq = ++presses_;
    press.mcu_time_us = time_us;
    send_side_frame(encoder_.encode(press));
  }
}

void UplinkStreamer::send_side_frame(const std::vector<std::uint8_t>& frame) {
  if (link_.write(frame) == mcu_link::WriteResult::NotSent) {
    ++side_frames_refused_;
  }
}

void UplinkStreamer::inject_garbage() {
  std::uniform_int_distribution<int> byte(1, 255);
  std::vector<std::uint8_t> garbage(17);
  for (auto& b : garbage) {
    b = static_cast<std::uint8_t>(byte(rng_));
  }
  garbage.push_back(0);  // ends as a frame would; the decoder must reject it
  send_side_frame(garbage);
}

void UplinkStreamer::log_frame(const mcu_link::ImuSampleMessage& imu, int sent, std::int64_t sent_at_ns) {
  log_ << imu.seq << ',' << imu.mcu_time_us;
  for (const auto c : imu.acc_counts) {
    log_ << ',' << c;
  }
  for (const auto c : imu.gyro_counts) {
    log_ << ',' << c;
  }
  log_ << ',' << sent << ',' << sent_at_ns << '\n';
}

}  // namespace gaitdds::mcu_sim

#include "gaitdds/sensor_bridge/downlink_gate.hpp"

#include <algorithm>
#include <chrono>

namespace gaitdds::sensor_bridge {
namespace {

std::int64_t ns(std::chrono::milliseconds ms) { return std::chrono::nanoseconds(ms).count(); }

}  // namespace

DownlinkGate::DownlinkGate(std::uint8_t device_index, const DownlinkTiming& timing, std::int64_t start_ns)
    : device_index_(device_index),
      deadline_ns_(ns(timing.deadline)),
      max_age_ns_(ns(timing.max_age)),
      invalid_repeat_ns_(ns(timing.invalid_repeat)),
      last_pair_ns_(start_ns) {}

void DownlinkGate::sample_received(std::uint32_t seq, std::int64_t now_ns, bool input_fault) {
  received_[seq % kHistory] = {seq, now_ns, input_fault};
}

const DownlinkGate::Received* DownlinkGate::received(std::uint32_t seq) const {
  const Received& r = received_[seq % kHistory];
  return (r.time_ns >= 0 && r.seq == seq) ? &r : nullptr;
}

std::optional<mcu_link::EstimateMessage> DownlinkGate::on_phase(const PhasePart& phase, std::int64_t now_ns) {
  phase_ = phase;
  return try_pair(now_ns);
}

std::optional<mcu_link::EstimateMessage> DownlinkGate::on_mode(const ModePart& mode, std::int64_t now_ns) {
  mode_ = mode;
  return try_pair(now_ns);
}

std::optional<mcu_link::EstimateMessage> DownlinkGate::try_pair(std::int64_t now_ns) {
  if (!phase_ || !mode_ || phase_->source_seq != mode_->source_seq) {
    return std::nullopt;
  }
  const std::uint32_t seq = phase_->source_seq;
  if (last_paired_seq_ == seq) {
    return std::nullopt;  // a repeated estimate for a sample already answered
  }
  last_paired_seq_ = seq;
  last_pair_ns_ = now_ns;
  ever_paired_ = true;

  mcu_link::EstimateMessage out;
  out.device_index = device_index_;
  out.source_seq = seq;
  out.phase_percent = phase_->phase_percent;
  out.slope_deg = phase_->slope_deg;
  out.mode = mode_->mode;
  out.mode_probabilities = mode_->probabilities;
  if (!phase_->valid || !mode_->valid) {
    out.invalid_reasons |= mcu_link::kInvalidStatusNotValid;
  }
  const Received* source = received(seq);
  if (source == nullptr || now_ns - source->time_ns > max_age_ns_) {
    out.invalid_reasons |= mcu_link::kInvalidEstimateTooOld;
  }
  if (source != nullptr) {
    out.age_us = static_cast<std::uint32_t>(std::clamp<std::int64_t>((now_ns - source->time_ns) / 1000, 0, UINT32_MAX));
    if (source->input_fault) {
      out.invalid_reasons |= mcu_link::kInvalidInputFault;
    }
  } else {
    out.age_us = UINT32_MAX;
  }
  if (!publishers_alive_) {
    out.invalid_reasons |= mcu_link::kInvalidPublisherLost;
  }
  out.valid = out.invalid_reasons == 0 ? 1 : 0;
  if (out.valid == 0) {
    last_invalid_ns_ = now_ns;
    ++invalid_sent_;
  } else {
    ++valid_sent_;
  }
  return out;
}

std::optional<mcu_link::EstimateMessage> DownlinkGate::on_tick(std::int64_t now_ns) {
  const bool late = now_ns - last_pair_ns_ > deadline_ns_;
  if ((!late && publishers_alive_) || now_ns - last_invalid_ns_ < invalid_repeat_ns_) {
    return std::nullopt;
  }
  mcu_link::EstimateMessage out;
  out.device_index = device_index_;
  out.valid = 0;
  out.source_seq = last_paired_seq_.value_or(0);
  out.age_us = UINT32_MAX;
  out.invalid_reasons = mcu_link::kInvalidWatchdog;
  if (late) {
    out.invalid_reasons |= ever_paired_ ? mcu_link::kInvalidEstimateLate : mcu_link::kInvalidNoEstimateYet;
  }
  if (!publishers_alive_) {
    out.invalid_reasons |= mcu_link::kInvalidPublisherLost;
  }
  last_invalid_ns_ = now_ns;
  ++invalid_sent_;
  return out;
}

}  // namespace gaitdds::sensor_bridge

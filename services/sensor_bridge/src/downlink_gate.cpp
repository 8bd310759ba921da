#include "gaitdds/sensor_bridge/downlink_gate.hpp"

#include <algorithm>
#include <chrono>

namespace gaitdds::sensor_bridge {
namespace {

std::int64_t ns(std::chrono::milliseconds ms) { return std::chrono::nanoseconds(ms).count(); }

}  // namespace

DownlinkGate::DownlinkGate(std::uint8_t device_index, const DownlinkTiming& timing,
                           const core::online::EstimateBounds& bounds, std::int64_t start_ns,
                           std::size_t window_samples)
    : device_index_(device_index),
      deadline_ns_(ns(timing.deadline)),
      max_age_ns_(ns(timing.max_age)),
      invalid_repeat_ns_(ns(timing.invalid_repeat)),
      bounds_(bounds),
      window_samples_(std::min(window_samples, kHistory)),
      last_pair_ns_(start_ns) {}

void DownlinkGate::restart_sequence() {
  last_paired_seq_.reset();
  pending_ = {};
  received_ = {};
}

void DownlinkGate::sample_received(std::uint32_t seq, std::int64_t now_ns, const SampleCondition& condition) {
  received_[seq % kHistory] = {seq, now_ns, condition};
}

// A missing sample of the window cannot have been saturated: the window was
// restarted or bridged by the services, which they report themselves.
bool DownlinkGate::window_saturated(std::uint32_t seq) const {
  for (std::size_t back = 0; back < window_samples_; ++back) {
    const Received* r = received(seq - static_cast<std::uint32_t>(back));
    if (r != nullptr && r->condition.saturated) {
      return true;
    }
  }
  return false;
}

const DownlinkGate::Received* DownlinkGate::received(std::uint32_t seq) const {
  const Received& r = received_[seq % kHistory];
  return (r.time_ns >= 0 && r.seq == seq) ? &r : nullptr;
}

DownlinkGate::Pending& DownlinkGate::pending_for(std::uint32_t seq) {
  PendingSlot& slot = pending_[seq % kPending];
  if (slot.seq != seq) {
    slot = PendingSlot{seq, Pending{}};  // whatever waited here is 32 samples old: past any max_age
  }
  return slot.pending;
}

// Counts an estimate for a sample the bridge never received (or forgot).
bool DownlinkGate::answers_received_sample(std::uint32_t seq) {
  if (received(seq) != nullptr) {
    return true;
  }
  ++unknown_sample_estimates_;
  return false;
}

std::optional<mcu_link::EstimateMessage> DownlinkGate::on_phase(const PhasePart& phase, std::int64_t now_ns) {
  if (!answers_received_sample(phase.source_seq)) {
    return std::nullopt;
  }
  pending_for(phase.source_seq).phase = phase;
  return try_pair(phase.source_seq, now_ns);
}

std::optional<mcu_link::EstimateMessage> DownlinkGate::on_mode(const ModePart& mode, std::int64_t now_ns) {
  if (!answers_received_sample(mode.source_seq)) {
    return std::nullopt;
  }
  pending_for(mode.source_seq).mode = mode;
  return try_pair(mode.source_seq, now_ns);
}

std::optional<mcu_link::EstimateMessage> DownlinkGate::try_pair(std::uint32_t seq, std::int64_t now_ns) {
  Pending& pending = pending_for(seq);
  if (!pending.phase || !pending.mode || pending.answered) {
    return std::nullopt;  // waiting for the other half, or a repeat of an answered sample
  }
  pending.answered = true;
  // Older than the newest answered sample (modulo-2^32 compare): answered, but not valid.
  const bool superseded = last_paired_seq_ && static_cast<std::int32_t>(seq - *last_paired_seq_) < 0;
  if (!superseded) {
    last_paired_seq_ = seq;
  }
  last_pair_ns_ = now_ns;
  ever_paired_ = true;

  const PhasePart& phase = *pending.phase;
  const ModePart& mode = *pending.mode;
  mcu_link::EstimateMessage out;
  out.device_index = device_index_;
  out.source_seq = seq;
  out.phase_percent = static_cast<float>(phase.values.phase_percent);
  out.slope_deg = static_cast<float>(phase.values.slope_deg);
  out.mode = static_cast<std::uint8_t>(std::clamp(mode.values.mode, 0, 255));
  for (std::size_t i = 0; i < 3; ++i) {
    out.mode_probabilities[i] = static_cast<float>(mode.values.probabilities[i]);
  }
  if (!phase.valid || !mode.valid) {
    out.invalid_reasons |= mcu_link::kInvalidStatusNotValid;
  }
  out.invalid_reasons |= value_checks(phase, mode);
  if (window_saturated(seq)) {
    out.invalid_reasons |= mcu_link::kInvalidSaturated;
  }
  if (superseded) {
    out.invalid_reasons |= mcu_link::kInvalidSuperseded;
  }
  const Received* source = received(seq);
  if (source == nullptr || now_ns - source->time_ns > max_age_ns_) {
    out.invalid_reasons |= mcu_link::kInvalidEstimateTooOld;
  }
  if (source != nullptr) {
    out.age_us = static_cast<std::uint32_t>(std::clamp<std::int64_t>((now_ns - source->time_ns) / 1000, 0, UINT32_MAX));
    if (source->condition.input_fault) {
      out.invalid_reasons |= mcu_link::kInvalidInputFault;
    }
    if (!source->condition.rate_ok) {
      out.invalid_reasons |= mcu_link::kInvalidSampleRate;
    }
  } else {
    out.age_us = UINT32_MAX;
  }
  if (!publishers_trusted()) {
    out.invalid_reasons |= mcu_link::kInvalidPublisherUntrusted;
  }
  out.valid = out.invalid_reasons == 0 ? 1 : 0;
  if (out.valid == 0) {
    count_invalid(out, now_ns);
  } else {
    ++valid_sent_;
  }
  return out;
}

// The services' own findings, and the same checks again for a half that
// claims to be valid: a forged or corrupted "valid" must not reach the MCU.
std::uint16_t DownlinkGate::value_checks(const PhasePart& phase, const ModePart& mode) const {
  std::uint16_t failed = (phase.failed_checks | mode.failed_checks) & core::online::estimate_check::kAll;
  if (phase.valid) {
    failed |= core::online::check_phase_estimate(phase.values, bounds_);
  }
  if (mode.valid) {
    failed |= core::online::check_mode_estimate(mode.values, bounds_);
  }
  // One half is wrong when they disagree, and the MCU cannot know which.
  if (phase.valid && mode.valid && failed == 0 &&
      core::online::mode_slope_disagreement(mode.values.mode, phase.values.slope_deg, bounds_) !=
          core::online::ModeSlopeDisagreement::kNone) {
    failed |= core::online::estimate_check::kModeSlopeDisagree;
  }
  return failed;
}

void DownlinkGate::count_invalid(const mcu_link::EstimateMessage& frame, std::int64_t now_ns) {
  last_invalid_ns_ = now_ns;
  ++invalid_sent_;
  invalid_by_reason_.add(frame.invalid_reasons);
}

std::optional<mcu_link::EstimateMessage> DownlinkGate::on_tick(std::int64_t now_ns) {
  const bool late = now_ns - last_pair_ns_ > deadline_ns_;
  if ((!late && !publisher_fault()) || now_ns - last_invalid_ns_ < invalid_repeat_ns_) {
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
  if (publisher_fault()) {
    out.invalid_reasons |= mcu_link::kInvalidPublisherUntrusted;
  }
  count_invalid(out, now_ns);
  return out;
}

}  // namespace gaitdds::sensor_bridge

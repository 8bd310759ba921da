#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "gaitdds/core/online/estimate_checks.hpp"
#include "gaitdds/core/paper_constants.hpp"
#include "gaitdds/mcu_link/messages.hpp"
#include "gaitdds/sensor_bridge/bridge_config.hpp"

namespace gaitdds::sensor_bridge {

// The estimator's answer for one sample, as far as the downlink needs it.
struct PhasePart {
  std::uint32_t source_seq = 0;
  bool valid = false;  // status ESTIMATE_VALID
  core::online::PhaseEstimateValues values;
  std::uint16_t failed_checks = 0;  // what the estimator's own checks found
};
// The classifier's answer for one sample.
struct ModePart {
  std::uint32_t source_seq = 0;
  bool valid = false;
  core::online::ModeEstimateValues values;
  std::uint16_t failed_checks = 0;
};

// What the bridge knows about one uplink sample when it arrives.
struct SampleCondition {
  bool input_fault = false;  // flagged invalid (MCU read error or a value out of range)
  bool saturated = false;    // an accelerometer or gyroscope axis at full scale
  bool rate_ok = true;       // the MCU's measured sample rate is the models'
};

// Decides, for one device, what goes down to the MCU and whether it may be
// acted on. No DDS and no clock of its own: times are passed in (monotonic
// ns), so every rule is testable. The rules (docs/services.md):
//  * an estimate goes down when the phase and the mode for the same sample
//    have both arrived, in whichever order — exactly one frame per sample;
//  * an estimate for a sample the bridge did not receive from the MCU (in
//    the last kHistory samples) is counted and dropped: it changes nothing;
//  * an answer completed after a newer sample's is never valid (superseded):
//    the MCU must not step back to an older estimate;
//  * it is valid only if both services said valid, both halves pass the
//    plausibility checks again here (the gate does not trust the wire), the
//    slope does not contradict the mode (mode_slope_disagreement), its
//    source sample is not older than max_age, both followed publishers are
//    alive and no second publisher writes for this device, the
//    bridge did not flag the source sample, the MCU's sample rate was the
//    models' when it arrived, and no sample of its window (the last
//    window_samples) was saturated;
//  * if no pair arrives for longer than the deadline, or a publisher is lost
//    or duplicated, an invalid frame goes down every invalid_repeat.
class DownlinkGate {
 public:
  DownlinkGate(std::uint8_t device_index, const DownlinkTiming& timing, const core::online::EstimateBounds& bounds,
               std::int64_t start_ns, std::size_t window_samples = core::paper::kWindowLengthSamples);

  // The uplink sample `seq` arrived at `now_ns` in `condition`.
  void sample_received(std::uint32_t seq, std::int64_t now_ns, const SampleCondition& condition);
  std::optional<mcu_link::EstimateMessage> on_phase(const PhasePart& phase, std::int64_t now_ns);
  std::optional<mcu_link::EstimateMessage> on_mode(const ModePart& mode, std::int64_t now_ns);
  void set_publishers_alive(bool alive) { publishers_alive_ = alive; }
  // Another writer publishes estimates for this device (EstimateWriters).
  void set_publisher_alarm(bool alarm) { publisher_alarm_ = alarm; }
  // The MCU started counting afresh (reset): older sequence numbers no
  // longer supersede new ones.
  void restart_sequence();
  // The watchdog: an invalid frame when the estimates are late or gone.
  std::optional<mcu_link::EstimateMessage> on_tick(std::int64_t now_ns);

  [[nodiscard]] std::uint64_t valid_sent() const { return valid_sent_; }
  [[nodiscard]] std::uint64_t invalid_sent() const { return invalid_sent_; }
  // Estimates dropped because the bridge never received their source sample.
  [[nodiscard]] std::uint64_t unknown_sample_estimates() const { return unknown_sample_estimates_; }
  // Invalid frames per reason: index i counts frames with bit 1 << i.
  [[nodiscard]] const std::array<std::uint64_t, 16>& invalid_by_reason() const { return invalid_by_reason_.counts(); }

 private:
  struct Received {
    std::uint32_t seq = 0;
    std::int64_t time_ns = -1;
    SampleCondition condition;
  };
  // Both halves of one sample's answer while they are being collected.
  struct Pending {
    std::optional<PhasePart> phase;
    std::optional<ModePart> mode;
    bool answered = false;
  };
  struct PendingSlot {
    std::uint32_t seq = 0;
    Pending pending;
  };
  std::optional<mcu_link::EstimateMessage> try_pair(std::uint32_t seq, std::int64_t now_ns);
  [[nodiscard]] std::uint16_t value_checks(const PhasePart& phase, const ModePart& mode) const;
  [[nodiscard]] bool window_saturated(std::uint32_t seq) const;
  void count_invalid(const mcu_link::EstimateMessage& frame, std::int64_t now_ns);
  Pending& pending_for(std::uint32_t seq);
  [[nodiscard]] const Received* received(std::uint32_t seq) const;
  [[nodiscard]] bool answers_received_sample(std::uint32_t seq);
  [[nodiscard]] bool publishers_trusted() const { return publishers_alive_ && !publisher_alarm_; }
  // What the watchdog reports: before the first estimate no publisher is
  // followed yet, which is "no estimate yet", not a lost publisher; an alarm
  // counts at any time.
  [[nodiscard]] bool publisher_fault() const { return publisher_alarm_ || (!publishers_alive_ && ever_paired_); }

  static constexpr std::size_t kHistory = 1024;  // 5 s at 200 Hz
  static constexpr std::size_t kPending = 32;    // how far the two services may drift apart (160 ms)

  std::uint8_t device_index_;
  std::int64_t deadline_ns_, max_age_ns_, invalid_repeat_ns_;
  core::online::EstimateBounds bounds_;
  std::size_t window_samples_;
  std::array<Received, kHistory> received_{};
  std::array<PendingSlot, kPending> pending_{};
  std::optional<std::uint32_t> last_paired_seq_;
  std::int64_t last_pair_ns_;
  std::int64_t last_invalid_ns_ = INT64_MIN / 2;
  bool ever_paired_ = false;
  bool publishers_alive_ = true;
  bool publisher_alarm_ = false;
  std::uint64_t unknown_sample_estimates_ = 0;
  std::uint64_t valid_sent_ = 0;
  std::uint64_t invalid_sent_ = 0;
  core::online::ReasonCounts invalid_by_reason_;
};

}  // namespace gaitdds::sensor_bridge

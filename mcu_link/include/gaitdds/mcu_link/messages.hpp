#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <variant>

#include "gaitdds/core/online/estimate_checks.hpp"

// The messages of the MCU link, exactly as docs/mcu-protocol.md specifies
// them: raw sensor units up, estimates in real units down.
namespace gaitdds::mcu_link {

inline constexpr std::uint8_t kProtocolVersion = 1;
// The same messages with a counter and a MAC (docs/mcu-protocol.md#authenticated-frames-version-2).
inline constexpr std::uint8_t kAuthenticatedProtocolVersion = 2;

enum class MessageType : std::uint8_t {
  ImuSample = 0x01,
  FootForce = 0x02,
  ModeButton = 0x03,
  Estimate = 0x81,
};

// ImuSampleMessage.status bits, set by the MCU firmware.
inline constexpr std::uint8_t kImuStatusReadError = 0x01;  // the IMU did not answer; values are not valid

// MCU → host, 200 Hz per device: one IMU reading in the sensor's own axes and
// raw counts (int16 full scale = the configured range).
struct ImuSampleMessage {
  std::uint8_t device_index = 0;
  std::uint8_t status = 0;  // kImuStatus* bits
  std::uint32_t seq = 0;    // +1 per sample, wraps at 2^32
  std::uint64_t mcu_time_us = 0;
  std::array<std::int16_t, 3> acc_counts{};
  std::array<std::int16_t, 3> gyro_counts{};
  friend bool operator==(const ImuSampleMessage&, const ImuSampleMessage&) = default;
};

// MCU → host, 200 Hz per device: the three foot force sensors, raw ADC counts.
struct FootForceMessage {
  std::uint8_t device_index = 0;
  std::uint8_t status = 0;
  std::uint32_t seq = 0;
  std::uint64_t mcu_time_us = 0;
  std::array<std::uint16_t, 3> force_counts{};  // heel, ball, toe
  friend bool operator==(const FootForceMessage&, const FootForceMessage&) = default;
};

// MCU → host, on each press of the hand-held mode button.
struct ModeButtonMessage {
  std::uint8_t device_index = 0;
  std::uint8_t mode = 0;  // 0 level walking, 1 stair ascent, 2 stair descent
  std::uint32_t press_seq = 0;
  std::uint64_t mcu_time_us = 0;
  std::uint8_t slope_known = 0;
  std::int16_t slope_centideg = 0;  // 0.01°, + ascent
  friend bool operator==(const ModeButtonMessage&, const ModeButtonMessage&) = default;
};

// EstimateMessage.invalid_reasons bits: why `valid` is 0. Several may be set.
inline constexpr std::uint16_t kInvalidNoEstimateYet = 0x0001;   // nothing received since start
inline constexpr std::uint16_t kInvalidEstimateLate = 0x0002;    // no new estimate within the deadline
inline constexpr std::uint16_t kInvalidEstimateTooOld = 0x0004;  // its source sample is older than the lifespan
inline constexpr std::uint16_t kInvalidPublisherUntrusted =
    0x0008;  // an estimating service lost liveliness, or a second writer publishes
inline constexpr std::uint16_t kInvalidStatusNotValid = 0x0010;  // the services themselves say not valid
inline constexpr std::uint16_t kInvalidInputFault = 0x0020;      // the source sample was flagged by the bridge
inline constexpr std::uint16_t kInvalidSuperseded = 0x0040;      // a newer sample was already answered
// The plausibility checks of an estimate (docs/safety.md), set by the
// service that found it or by the bridge's own check of a "valid" estimate.
inline constexpr std::uint16_t kInvalidNotFinite = core::online::estimate_check::kNotFinite;
inline constexpr std::uint16_t kInvalidPhaseOutOfRange = core::online::estimate_check::kPhaseOutOfRange;
inline constexpr std::uint16_t kInvalidSlopeOutOfRange = core::online::estimate_check::kSlopeOutOfRange;
inline constexpr std::uint16_t kInvalidModeOutOfRange = core::online::estimate_check::kModeOutOfRange;
inline constexpr std::uint16_t kInvalidLowConfidence = core::online::estimate_check::kLowConfidence;
inline constexpr std::uint16_t kInvalidSampleRate = 0x1000;  // the MCU's rate is not the models' (or not known yet)
inline constexpr std::uint16_t kInvalidSaturated = 0x2000;   // a sample in the answer's window was at full scale
inline constexpr std::uint16_t kInvalidModeSlopeDisagree = core::online::estimate_check::kModeSlopeDisagree;
inline constexpr std::uint16_t kInvalidWatchdog = 0x8000;  // not an answer to a new sample: the watchdog's

// "late, publisher lost": the names of the set bits of invalid_reasons, as
// docs/mcu-protocol.md lists them.
[[nodiscard]] std::string describe_invalid_reasons(std::uint16_t reasons);
// repeat of "do not act" (source_seq = last answered)

// Host → MCU: the newest estimate for one device, or the order not to use any.
struct EstimateMessage {
  std::uint8_t device_index = 0;
  std::uint8_t valid = 0;  // 1: may be acted on; 0: must not (see invalid_reasons)
  std::uint16_t invalid_reasons = 0;
  std::uint32_t source_seq = 0;  // seq of the ImuSampleMessage it was computed from
  float phase_percent = 0.0F;    // [0, 100)
  float slope_deg = 0.0F;
  std::uint8_t mode = 0;  // 0 LW, 1 SA, 2 SD
  std::array<float, 3> mode_probabilities{};
  std::uint32_t age_us = 0;  // from the bridge receiving the source sample to sending this
  friend bool operator==(const EstimateMessage&, const EstimateMessage&) = default;
};

using Message = std::variant<ImuSampleMessage, FootForceMessage, ModeButtonMessage, EstimateMessage>;

}  // namespace gaitdds::mcu_link

#pragma once

#include <gaitdds/msg/gaitdds.h>  // SAMPLE_FLAG_*: the generated types only, no DDS

#include <cstdint>
#include <optional>

#include "gaitdds/core/online/sequence_tracker.hpp"
#include "gaitdds/mcu_link/messages.hpp"
#include "gaitdds/mcu_link/raw_units.hpp"
#include "gaitdds/sensor_bridge/bridge_config.hpp"

namespace gaitdds::sensor_bridge {

// One IMU frame after the checks: in SI units in the shank frame, with flags.
struct CheckedImuSample {
  mcu_link::ConvertedImu imu;
  std::uint32_t flags = 0;          // msg::SAMPLE_FLAG_* bits
  core::online::SequenceStep step;  // Gap: step.missing samples were lost; Restart: the MCU counts afresh
  bool time_backwards = false;      // mcu_time_us went back
  bool read_error = false;          // the MCU could not read the IMU
};

// The uplink checks of one device, with no DDS and no clock: the owner of
// the MCU's sequence numbers on their way in. A duplicate or late frame is
// dropped here (it never reaches gait/imu); a gap or a restart is passed on
// with SAMPLE_FLAG_SEQUENCE_GAP so that the estimator and classifier know
// their window is broken. The downlink gate pairs answers with what passed.
class UplinkChecker {
 public:
  explicit UplinkChecker(const DeviceConfig& device) : device_(device) {}

  // std::nullopt: a duplicate of, or older than, a sample already passed on.
  [[nodiscard]] std::optional<CheckedImuSample> check(const mcu_link::ImuSampleMessage& frame);
  // The last sample passed on, for messages about the one dropped.
  [[nodiscard]] std::optional<std::uint32_t> last_seq() const { return sequence_.last(); }

 private:
  const DeviceConfig& device_;
  core::online::SequenceTracker sequence_;
  std::optional<std::uint64_t> last_mcu_time_us_;
};

}  // namespace gaitdds::sensor_bridge

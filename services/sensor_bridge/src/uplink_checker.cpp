#include "gaitdds/sensor_bridge/uplink_checker.hpp"

namespace gaitdds::sensor_bridge {

using Kind = core::online::SequenceStep::Kind;

std::optional<CheckedImuSample> UplinkChecker::check(const mcu_link::ImuSampleMessage& frame) {
  CheckedImuSample sample;
  sample.step = sequence_.next(frame.seq);
  if (sample.step.kind == Kind::Duplicate) {
    return std::nullopt;
  }
  if (sample.step.kind == Kind::Gap || sample.step.kind == Kind::Restart) {
    sample.flags |= msg::SAMPLE_FLAG_SEQUENCE_GAP;
  }
  sample.time_backwards = last_mcu_time_us_ && frame.mcu_time_us < *last_mcu_time_us_;
  if (sample.time_backwards) {
    sample.flags |= msg::SAMPLE_FLAG_TIME_BACKWARDS;
  }
  last_mcu_time_us_ = frame.mcu_time_us;
  sample.read_error = (frame.status & mcu_link::kImuStatusReadError) != 0;
  if (sample.read_error) {
    sample.flags |= msg::SAMPLE_FLAG_VALUE_INVALID;
  }
  sample.imu = mcu_link::convert_imu(frame.acc_counts, frame.gyro_counts, device_.ranges, device_.mounting);
  sample.flags |= (sample.imu.acc_saturated ? msg::SAMPLE_FLAG_ACC_SATURATED : 0U) |
                  (sample.imu.gyro_saturated ? msg::SAMPLE_FLAG_GYRO_SATURATED : 0U);
  return sample;
}

}  // namespace gaitdds::sensor_bridge

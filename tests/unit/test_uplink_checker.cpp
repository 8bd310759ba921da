// The bridge's uplink checks without DDS: sequence, MCU time, read errors, saturation, button presses.
#include <gtest/gtest.h>

#include <gaitdds/msg/gaitdds.h>

#include "gaitdds/sensor_bridge/imu_history_store.hpp"
#include "gaitdds/sensor_bridge/press_placement.hpp"
#include "gaitdds/sensor_bridge/uplink_checker.hpp"

using namespace gaitdds;
using sensor_bridge::UplinkChecker;
using Kind = core::online::SequenceStep::Kind;

namespace {

mcu_link::ImuSampleMessage frame(std::uint32_t seq, std::uint64_t mcu_time_us) {
  mcu_link::ImuSampleMessage m;
  m.seq = seq;
  m.mcu_time_us = mcu_time_us;
  m.acc_counts = {0, -2048, 0};
  return m;
}

}  // namespace

TEST(UplinkChecker, DropsDuplicatesAndFlagsGapsAndRestarts) {
  const sensor_bridge::DeviceConfig device;
  UplinkChecker checker(device);
  ASSERT_TRUE(checker.check(frame(1010, 1000)));
  const auto in_order = checker.check(frame(1011, 6000));
  ASSERT_TRUE(in_order);
  EXPECT_EQ(in_order->flags, 0U);
  EXPECT_FALSE(checker.check(frame(1011, 6000))) << "a duplicate never reaches gait/imu";
  EXPECT_FALSE(checker.check(frame(1009, 6000))) << "nor a late sample";
  EXPECT_EQ(checker.last_seq(), 1011U);

  const auto gap = checker.check(frame(1015, 26000));
  ASSERT_TRUE(gap);
  EXPECT_EQ(gap->step.kind, Kind::Gap);
  EXPECT_EQ(gap->step.missing, 3U);
  EXPECT_EQ(gap->flags, msg::SAMPLE_FLAG_SEQUENCE_GAP);

  const auto restart = checker.check(frame(0, 30000));  // far back (> 200): the MCU rebooted
  ASSERT_TRUE(restart);
  EXPECT_EQ(restart->step.kind, Kind::Restart);
  EXPECT_NE(restart->flags & msg::SAMPLE_FLAG_SEQUENCE_GAP, 0U);
}

TEST(UplinkChecker, FlagsTimeGoingBackReadErrorsAndSaturation) {
  sensor_bridge::DeviceConfig device;
  device.ranges.acc_range_g = 16.0;
  UplinkChecker checker(device);
  ASSERT_TRUE(checker.check(frame(1, 5000)));
  const auto back = checker.check(frame(2, 4000));
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->time_backwards);
  EXPECT_EQ(back->flags, msg::SAMPLE_FLAG_TIME_BACKWARDS);

  auto bad = frame(3, 10000);
  bad.status = mcu_link::kImuStatusReadError;
  bad.acc_counts = {32767, 0, 0};
  bad.gyro_counts = {0, 0, -32768};
  const auto checked = checker.check(bad);
  ASSERT_TRUE(checked);
  EXPECT_TRUE(checked->read_error);
  EXPECT_EQ(checked->flags,
            msg::SAMPLE_FLAG_VALUE_INVALID | msg::SAMPLE_FLAG_ACC_SATURATED | msg::SAMPLE_FLAG_GYRO_SATURATED);
  EXPECT_NEAR(checked->imu.acc_mps2[0] * checked->imu.acc_mps2[0] +
                  checked->imu.acc_mps2[1] * checked->imu.acc_mps2[1] +
                  checked->imu.acc_mps2[2] * checked->imu.acc_mps2[2],
              (16.0 * 9.80665) * (16.0 * 9.80665), 20.0 * 16.0 * 9.80665);
}

namespace {

using gaitdds::sensor_bridge::PressPlacement;

TEST(PressPlacement, APressLandsOnTheSampleOfItsMoment) {
  PressPlacement presses(200.0);
  EXPECT_FALSE(presses.sample_of_press(1000).has_value());  // no sample yet: nothing to refer to
  presses.imu_sample(650, 3'250'000);
  EXPECT_EQ(presses.sample_of_press(3'250'000), 650U);  // sent with the sample
  EXPECT_EQ(presses.sample_of_press(3'252'600), 651U);  // 2.6 ms later: the next sample's moment
  EXPECT_EQ(presses.sample_of_press(3'240'000), 648U);  // pressed 10 ms before, sent late
  EXPECT_EQ(presses.sample_of_press(0), 0U);            // before the first sample: the first
  presses.restart();
  EXPECT_FALSE(presses.sample_of_press(3'250'000).has_value());
}

}  // namespace

namespace {
msg::ImuSample published(const std::string& device_id, std::uint32_t seq) {
  msg::ImuSample sample;
  sample.device_id(device_id);
  sample.seq(seq);
  return sample;
}
}  // namespace

TEST(ImuHistoryStore, KeepsTheNewestSamplesOfEachDeviceOldestFirst) {
  sensor_bridge::ImuHistoryStore store({"left_shank", "right_shank"}, 4);
  EXPECT_TRUE(store.history_of("left_shank").samples().empty());
  for (std::uint32_t seq = 10; seq < 16; ++seq) {
    store.keep(published("left_shank", seq));
  }
  store.keep(published("right_shank", 99));
  store.keep(published("elbow", 1));  // not configured: not kept
  const msg::ImuHistory left = store.history_of("left_shank");
  EXPECT_EQ(left.device_id().to_string(), "left_shank");
  ASSERT_EQ(left.samples().size(), 4U);
  for (std::uint32_t k = 0; k < 4; ++k) {
    EXPECT_EQ(left.samples()[k].seq(), 12U + k);
  }
  ASSERT_EQ(store.history_of("right_shank").samples().size(), 1U);
  EXPECT_TRUE(store.history_of("elbow").samples().empty());
  EXPECT_THROW(sensor_bridge::ImuHistoryStore({"a"}, 0), std::invalid_argument);
  EXPECT_THROW(sensor_bridge::ImuHistoryStore({"a"}, msg::IMU_HISTORY_MAX_SAMPLES + 1), std::invalid_argument);
}

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gaitdds/msg/gaitddsPubSubTypes.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gaitdds/core/online/estimate_checks.hpp"

using namespace gaitdds::msg;
using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

// Serialises `sample` with its generated PubSubType, deserialises into a fresh
// object and returns it.
template <typename PubSubType, typename T>
T round_trip(const T& sample) {
  PubSubType type;
  T copy = sample;
  const uint32_t size = type.getSerializedSizeProvider(&copy)();
  EXPECT_LE(size, type.m_typeSize) << "serialised size exceeds the type's declared maximum";
  SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&copy, &payload));
  T decoded;
  EXPECT_TRUE(type.deserialize(&payload, &decoded));
  return decoded;
}

template <typename PubSubType, typename T>
InstanceHandle_t key_of(const T& sample) {
  PubSubType type;
  T copy = sample;
  InstanceHandle_t handle;
  EXPECT_TRUE(type.m_isGetKeyDefined);
  EXPECT_TRUE(type.getKey(&copy, &handle, false));
  return handle;
}

// Same key fields, other payload → same instance; other key → other instance.
template <typename PubSubType, typename T, typename ChangePayload, typename ChangeKey>
void expect_keyed_by(T sample, ChangePayload change_payload, ChangeKey change_key) {
  const InstanceHandle_t original = key_of<PubSubType>(sample);
  change_payload(sample);
  EXPECT_EQ(key_of<PubSubType>(sample), original) << "a non-key field changed the instance";
  change_key(sample);
  EXPECT_NE(key_of<PubSubType>(sample), original) << "the key field does not select the instance";
}

ImuSample make_imu() {
  ImuSample s;
  s.device_id("left_shank");
  s.seq(4294967295U);
  s.mcu_time_us(123456789012ULL);
  s.host_time_ns(1765600000123456789LL);
  s.acc_mps2({9.81, -0.5, 0.125});
  s.gyro_radps({0.01, -4.5, 3.25});
  s.flags(SAMPLE_FLAG_ACC_SATURATED | SAMPLE_FLAG_SEQUENCE_GAP);
  return s;
}

}  // namespace

TEST(TopicTypes, ImuSampleRoundTripsAndIsKeyedByDevice) {
  const ImuSample s = make_imu();
  EXPECT_EQ((round_trip<ImuSamplePubSubType>(s)), s);
  expect_keyed_by<ImuSamplePubSubType>(
      s, [](ImuSample& x) { x.seq(x.seq() + 1); }, [](ImuSample& x) { x.device_id("right_shank"); });
}

TEST(TopicTypes, ImuSampleKeepsNaNFlagsAndTheLongestDeviceId) {
  ImuSample s = make_imu();
  s.device_id(std::string(DEVICE_ID_MAX_LENGTH, 'd'));
  s.acc_mps2()[1] = std::numeric_limits<double>::quiet_NaN();
  s.flags(SAMPLE_FLAG_VALUE_INVALID);
  const ImuSample decoded = round_trip<ImuSamplePubSubType>(s);
  EXPECT_EQ(decoded.device_id().size(), DEVICE_ID_MAX_LENGTH);
  EXPECT_TRUE(std::isnan(decoded.acc_mps2()[1]));
  EXPECT_EQ(decoded.flags(), SAMPLE_FLAG_VALUE_INVALID);
}

TEST(TopicTypes, ContactSampleRoundTripsAndIsKeyedByDevice) {
  ContactSample s;
  s.device_id("right_foot");
  s.seq(7);
  s.mcu_time_us(35000);
  s.host_time_ns(-1);
  s.heel_force(812.5);
  s.ball_force(0.0);
  s.toe_force(12.25);
  s.flags(0);
  EXPECT_EQ((round_trip<ContactSamplePubSubType>(s)), s);
  expect_keyed_by<ContactSamplePubSubType>(
      s, [](ContactSample& x) { x.heel_force(1.0); }, [](ContactSample& x) { x.device_id("left_foot"); });
}

TEST(TopicTypes, ModeLabelRoundTripsAndIsKeyedByDevice) {
  ModeLabel s;
  s.device_id("left_shank");
  s.seq(3);
  s.mode(STAIR_DESCENT);
  s.slope_known(true);
  s.slope_deg(-26.0);
  EXPECT_EQ((round_trip<ModeLabelPubSubType>(s)), s);
  expect_keyed_by<ModeLabelPubSubType>(
      s, [](ModeLabel& x) { x.mode(LEVEL_WALKING); }, [](ModeLabel& x) { x.device_id("right_shank"); });
}

TEST(TopicTypes, GaitPhaseEstimateRoundTripsAndIsKeyedByDevice) {
  GaitPhaseEstimate s;
  s.device_id("left_shank");
  s.source_seq(1000);
  s.source_mcu_time_us(5000000);
  s.source_host_time_ns(1765600000000000000LL);
  s.publish_host_time_ns(1765600000000150000LL);
  s.phase_percent(63.0);
  s.phase_x(-0.6374);
  s.phase_y(-0.7705);
  s.slope_deg(19.5);
  s.status(ESTIMATE_INPUT_GAP);
  EXPECT_EQ((round_trip<GaitPhaseEstimatePubSubType>(s)), s);
  expect_keyed_by<GaitPhaseEstimatePubSubType>(
      s, [](GaitPhaseEstimate& x) { x.status(ESTIMATE_VALID); },
      [](GaitPhaseEstimate& x) { x.device_id("right_shank"); });
}

TEST(TopicTypes, ModeEstimateRoundTripsAndIsKeyedByDevice) {
  ModeEstimate s;
  s.device_id("right_shank");
  s.source_seq(99);
  s.mode(STAIR_ASCENT);
  s.probabilities({0.01, 0.98, 0.01});
  s.status(ESTIMATE_VALID);
  EXPECT_EQ((round_trip<ModeEstimatePubSubType>(s)), s);
  expect_keyed_by<ModeEstimatePubSubType>(
      s, [](ModeEstimate& x) { x.probabilities()[0] = 0.5; }, [](ModeEstimate& x) { x.device_id("left_shank"); });
}

TEST(TopicTypes, CalibrationRoundTripsAndIsKeyedByDevice) {
  Calibration s;
  s.device_id("left_shank");
  s.feature_mean({9.7, 0.2, 0.01, 9.7, 0.2, 0.01});
  s.feature_std({3.1, 2.2, 2.4, 0.6, 0.5, 0.4});
  s.source(CALIBRATION_ONLINE);
  s.samples_used(2000);
  s.computed_host_time_ns(1765600000000000000LL);
  EXPECT_EQ((round_trip<CalibrationPubSubType>(s)), s);
  expect_keyed_by<CalibrationPubSubType>(
      s, [](Calibration& x) { x.samples_used(1); }, [](Calibration& x) { x.device_id("right_shank"); });
}

TEST(TopicTypes, ServiceStatusRoundTripsAndIsKeyedByServiceAndHost) {
  ServiceStatus s;
  s.service_name("estimator");
  s.host_name("companion-1");
  s.state(SERVICE_DEGRADED);
  s.uptime_ms(61000);
  s.samples_in(12000);
  s.samples_out(11990);
  s.samples_rejected(10);
  s.sequence_gaps(2);
  s.deadline_misses(1);
  s.latency_median_us(42.5);
  s.latency_max_us(900.0);
  s.model_id("estimator-sim-v1");
  s.message("input gap of 12 samples on left_shank");
  EXPECT_EQ((round_trip<ServiceStatusPubSubType>(s)), s);
  expect_keyed_by<ServiceStatusPubSubType>(
      s, [](ServiceStatus& x) { x.samples_in(1); }, [](ServiceStatus& x) { x.service_name("classifier"); });
  expect_keyed_by<ServiceStatusPubSubType>(
      s, [](ServiceStatus& x) { x.state(SERVICE_RUNNING); }, [](ServiceStatus& x) { x.host_name("bridge-1"); });
}

// A full batch of the longest device ids fits the type's bound and one UDP
// datagram (Fast DDS sends up to 64000 bytes unfragmented), and the batch
// topics are keyless: the devices' instances are the samples inside.
TEST(TopicTypes, AFullBatchRoundTripsInOneDatagramWithoutAKey) {
  constexpr std::uint32_t kDatagramBytes = 64000;
  ImuSampleBatch imu;
  GaitPhaseEstimateBatch phase;
  ModeEstimateBatch mode;
  for (std::uint32_t k = 0; k < SAMPLE_BATCH_MAX_SAMPLES; ++k) {
    ImuSample s = make_imu();
    s.device_id(std::string(DEVICE_ID_MAX_LENGTH - 3, 'd') + std::to_string(100 + k % 900));
    s.seq(k);
    imu.samples().push_back(s);
    GaitPhaseEstimate p;
    p.device_id(s.device_id());
    p.source_seq(k);
    p.status(ESTIMATE_VALID);
    phase.estimates().push_back(p);
    ModeEstimate m;
    m.device_id(s.device_id());
    m.source_seq(k);
    m.probabilities({0.2, 0.3, 0.5});
    mode.estimates().push_back(m);
  }
  EXPECT_EQ((round_trip<ImuSampleBatchPubSubType>(imu)), imu);
  EXPECT_EQ((round_trip<GaitPhaseEstimateBatchPubSubType>(phase)), phase);
  EXPECT_EQ((round_trip<ModeEstimateBatchPubSubType>(mode)), mode);
  EXPECT_LT(ImuSampleBatchPubSubType().getSerializedSizeProvider(&imu)(), kDatagramBytes);
  EXPECT_LT(GaitPhaseEstimateBatchPubSubType().getSerializedSizeProvider(&phase)(), kDatagramBytes);
  EXPECT_LT(ModeEstimateBatchPubSubType().getSerializedSizeProvider(&mode)(), kDatagramBytes);
  EXPECT_FALSE(ImuSampleBatchPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(GaitPhaseEstimateBatchPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(ModeEstimateBatchPubSubType().m_isGetKeyDefined);
}

TEST(TopicTypes, EnumeratorsHaveTheDocumentedWireValues) {
  // Other DDS applications decode these as integers: they must never move.
  EXPECT_EQ(static_cast<int>(LEVEL_WALKING), 0);
  EXPECT_EQ(static_cast<int>(STAIR_ASCENT), 1);
  EXPECT_EQ(static_cast<int>(STAIR_DESCENT), 2);
  EXPECT_EQ(IDL_VERSION, 2U);
  EXPECT_EQ(static_cast<int>(ESTIMATE_UNKNOWN), 0);
  EXPECT_EQ(static_cast<int>(ESTIMATE_FAULT), 1);
  EXPECT_EQ(static_cast<int>(ESTIMATE_IMPLAUSIBLE), 5);
  EXPECT_EQ(static_cast<int>(ESTIMATE_VALID), 6);
  EXPECT_EQ(static_cast<int>(SERVICE_STATE_UNKNOWN), 0);
  EXPECT_EQ(static_cast<int>(CALIBRATION_SOURCE_UNKNOWN), 0);
}

TEST(TopicTypes, ADefaultInitialisedMessageIsNeverValid) {
  EXPECT_NE(GaitPhaseEstimate().status(), ESTIMATE_VALID);
  EXPECT_NE(ModeEstimate().status(), ESTIMATE_VALID);
  EXPECT_EQ(GaitPhaseEstimate().status(), ESTIMATE_UNKNOWN);
  EXPECT_EQ(ServiceStatus().state(), SERVICE_STATE_UNKNOWN);
  EXPECT_EQ(Calibration().source(), CALIBRATION_SOURCE_UNKNOWN);
}

TEST(TopicTypes, EstimateCheckBitsAreTheCoresAndTheDownlinks) {
  namespace check = gaitdds::core::online::estimate_check;
  EXPECT_EQ(ESTIMATE_CHECK_NOT_FINITE, check::kNotFinite);
  EXPECT_EQ(ESTIMATE_CHECK_PHASE_RANGE, check::kPhaseOutOfRange);
  EXPECT_EQ(ESTIMATE_CHECK_SLOPE_RANGE, check::kSlopeOutOfRange);
  EXPECT_EQ(ESTIMATE_CHECK_MODE_RANGE, check::kModeOutOfRange);
  EXPECT_EQ(ESTIMATE_CHECK_LOW_CONFIDENCE, check::kLowConfidence);
}

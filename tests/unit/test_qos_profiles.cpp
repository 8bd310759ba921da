#include <gtest/gtest.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <fstream>
#include <sstream>

#include "dds_suite.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "test_support.hpp"

using namespace gaitdds::service;
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

double seconds(const eprosima::fastrtps::Duration_t& d) { return d.seconds + d.nanosec * 1e-9; }

fdds::DataWriterQos writer_qos(fdds::Publisher& publisher, const char* profile) {
  fdds::DataWriterQos qos;
  EXPECT_EQ(publisher.get_datawriter_qos_from_profile(profile, qos), ReturnCode_t::RETCODE_OK) << profile;
  return qos;
}
fdds::DataReaderQos reader_qos(fdds::Subscriber& subscriber, const char* profile) {
  fdds::DataReaderQos qos;
  EXPECT_EQ(subscriber.get_datareader_qos_from_profile(profile, qos), ReturnCode_t::RETCODE_OK) << profile;
  return qos;
}

class QosProfiles : public gaitdds::test::DdsSuite<77> {};

}  // namespace

TEST_F(QosProfiles, TheShippedFileLoads) {
  EXPECT_EQ(fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(gaitdds::test::kShippedProfiles),
            ReturnCode_t::RETCODE_OK);
}

TEST_F(QosProfiles, LatencyCriticalTopicsHaveTwoPeriodDeadlinesAndFastLiveliness) {
  for (const char* profile : {profiles::kImuWriter, profiles::kEstimateWriter}) {
    SCOPED_TRACE(profile);
    const fdds::DataWriterQos qos = writer_qos(session_->publisher(), profile);
    EXPECT_DOUBLE_EQ(seconds(qos.deadline().period), 0.010);
    EXPECT_EQ(qos.liveliness().kind, fdds::AUTOMATIC_LIVELINESS_QOS);
    EXPECT_LE(seconds(qos.liveliness().lease_duration), 0.100);
    EXPECT_LT(seconds(qos.liveliness().announcement_period), seconds(qos.liveliness().lease_duration));
    EXPECT_EQ(qos.publish_mode().kind, fdds::SYNCHRONOUS_PUBLISH_MODE);
    // A lost datagram is repaired within a sample period or two, not after
    // the 3 s default: on a lossy link it then still arrives within max_age.
    EXPECT_LE(seconds(qos.reliable_writer_qos().times.heartbeatPeriod), 0.005);
  }
  for (const char* profile : {profiles::kImuReader, profiles::kEstimateReader}) {
    SCOPED_TRACE(profile);
    const fdds::DataReaderQos qos = reader_qos(session_->subscriber(), profile);
    EXPECT_DOUBLE_EQ(seconds(qos.deadline().period), 0.010);
    EXPECT_LE(seconds(qos.liveliness().lease_duration), 0.100);
  }
}

TEST_F(QosProfiles, EstimatesHaveALifespanAndStateReachesLateJoiners) {
  EXPECT_DOUBLE_EQ(seconds(writer_qos(session_->publisher(), profiles::kEstimateWriter).lifespan().duration), 0.050);
  EXPECT_EQ(writer_qos(session_->publisher(), profiles::kLatchedWriter).durability().kind,
            fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(reader_qos(session_->subscriber(), profiles::kLatchedReader).durability().kind,
            fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  const fdds::DataReaderQos recorder = reader_qos(session_->subscriber(), profiles::kRecorderReader);
  EXPECT_EQ(recorder.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_GE(recorder.history().depth, 1000);
}

// Measured with devices coming and going (bench/churn/run.sh): with the 3 s
// default a lost calibration reached the classifier 5.6 s late, after its
// device had gone.
TEST_F(QosProfiles, ALostCalibrationIsRepairedWithinATenthOfASecond) {
  EXPECT_LE(
      seconds(writer_qos(session_->publisher(), profiles::kLatchedWriter).reliable_writer_qos().times.heartbeatPeriod),
      0.100);
}

TEST_F(QosProfiles, EveryProfileTakesHundredsOfDevicesNotFastDdsDefaultOfTen) {
  for (const char* profile :
       {profiles::kImuWriter, profiles::kEstimateWriter, profiles::kLabelWriter, profiles::kLatchedWriter,
        profiles::kHistoryWriter, profiles::kHistoryRequestWriter, profiles::kReplayWriter}) {
    SCOPED_TRACE(profile);
    const fdds::DataWriterQos qos = writer_qos(session_->publisher(), profile);
    EXPECT_GE(qos.resource_limits().max_instances, 256);
    EXPECT_EQ(qos.resource_limits().max_samples_per_instance, qos.history().depth);
  }
  for (const char* profile :
       {profiles::kImuReader, profiles::kEstimateReader, profiles::kDownlinkReader, profiles::kLabelReader,
        profiles::kLatchedReader, profiles::kRecorderReader, profiles::kRecorderLatchedReader,
        profiles::kLiveViewReader, profiles::kHistoryReader, profiles::kHistoryRequestReader}) {
    SCOPED_TRACE(profile);
    const fdds::DataReaderQos qos = reader_qos(session_->subscriber(), profile);
    EXPECT_GE(qos.resource_limits().max_instances, 256);
    EXPECT_EQ(qos.resource_limits().max_samples_per_instance, qos.history().depth);
  }
}

TEST_F(QosProfiles, TheBridgesEstimateReadersHaveNoLifespanWhichWouldCompareTwoHostsClocks) {
  EXPECT_EQ(reader_qos(session_->subscriber(), profiles::kDownlinkReader).lifespan().duration,
            eprosima::fastrtps::c_TimeInfinite);
  EXPECT_DOUBLE_EQ(seconds(reader_qos(session_->subscriber(), profiles::kEstimateReader).lifespan().duration), 0.050);
  const fdds::DataReaderQos downlink = reader_qos(session_->subscriber(), profiles::kDownlinkReader);
  EXPECT_EQ(downlink.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_DOUBLE_EQ(seconds(downlink.deadline().period), 0.010);
  EXPECT_LE(seconds(downlink.liveliness().lease_duration), 0.100);
}

namespace {

// What a batch profile must promise as its one-by-one profile does: the
// same QoS per topic as the other per device, and memory as large as each
// batch rather than 256 samples for every slot. Writers and readers alike.
template <typename Qos>
void expect_same_promises(const Qos& batch, const Qos& one) {
  EXPECT_EQ(batch.reliability().kind, one.reliability().kind);
  EXPECT_EQ(batch.durability().kind, one.durability().kind);
  EXPECT_EQ(batch.history().depth, one.history().depth);
  EXPECT_EQ(batch.resource_limits().max_samples, batch.history().depth);
  EXPECT_EQ(batch.deadline().period, one.deadline().period);
  EXPECT_EQ(batch.lifespan().duration, one.lifespan().duration);
  EXPECT_EQ(batch.liveliness().lease_duration, one.liveliness().lease_duration);
  EXPECT_EQ(batch.endpoint().history_memory_policy, eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE);
}

}  // namespace

TEST_F(QosProfiles, BatchProfilesPromiseWhatTheirOneByOneProfilesDo) {
  const std::pair<const char*, const char*> writers[] = {{profiles::kImuBatchWriter, profiles::kImuWriter},
                                                         {profiles::kEstimateBatchWriter, profiles::kEstimateWriter}};
  for (const auto& [batch_profile, profile] : writers) {
    SCOPED_TRACE(batch_profile);
    const fdds::DataWriterQos batch = writer_qos(session_->publisher(), batch_profile);
    const fdds::DataWriterQos one = writer_qos(session_->publisher(), profile);
    expect_same_promises(batch, one);
    EXPECT_EQ(batch.liveliness().announcement_period, one.liveliness().announcement_period);
    EXPECT_EQ(batch.publish_mode().kind, one.publish_mode().kind);
    EXPECT_EQ(batch.reliable_writer_qos().times.heartbeatPeriod, one.reliable_writer_qos().times.heartbeatPeriod);
  }
  const std::pair<const char*, const char*> readers[] = {{profiles::kImuBatchReader, profiles::kImuReader},
                                                         {profiles::kDownlinkBatchReader, profiles::kDownlinkReader},
                                                         {profiles::kRecorderBatchReader, profiles::kRecorderReader},
                                                         {profiles::kLiveViewBatchReader, profiles::kLiveViewReader}};
  for (const auto& [batch_profile, profile] : readers) {
    SCOPED_TRACE(batch_profile);
    expect_same_promises(reader_qos(session_->subscriber(), batch_profile),
                         reader_qos(session_->subscriber(), profile));
  }
}

TEST_F(QosProfiles, HistoryRequestsAndAnswersAreReliableAndTheLargeAnswerIsSentInFragments) {
  for (const char* profile : {profiles::kHistoryRequestWriter, profiles::kHistoryWriter}) {
    SCOPED_TRACE(profile);
    const fdds::DataWriterQos qos = writer_qos(session_->publisher(), profile);
    EXPECT_EQ(qos.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(qos.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  }
  for (const char* profile : {profiles::kHistoryRequestReader, profiles::kHistoryReader}) {
    SCOPED_TRACE(profile);
    EXPECT_EQ(reader_qos(session_->subscriber(), profile).reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  }
  const fdds::DataWriterQos history = writer_qos(session_->publisher(), profiles::kHistoryWriter);
  EXPECT_EQ(history.publish_mode().kind, fdds::ASYNCHRONOUS_PUBLISH_MODE);
  EXPECT_EQ(history.endpoint().history_memory_policy, eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE);
  EXPECT_LE(seconds(history.reliable_writer_qos().times.heartbeatPeriod), 0.020);
}

TEST_F(QosProfiles, ParticipantsDropADeadHostWithinASecond) {
  fdds::DomainParticipantQos qos;
  ASSERT_EQ(
      fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile("gaitdds_participant", qos),
      ReturnCode_t::RETCODE_OK);
  EXPECT_LE(seconds(qos.wire_protocol().builtin.discovery_config.leaseDuration), 1.0);
}

TEST_F(QosProfiles, TheDiscoveryClientFindsTheServerOfId0AndDropsADeadHostAsFast) {
  fdds::DomainParticipantQos qos;
  ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                "gaitdds_participant_discovery_client", qos),
            ReturnCode_t::RETCODE_OK);
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(discovery.discoveryProtocol, eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(discovery.m_DiscoveryServers.size(), 1U);
  std::ostringstream prefix;
  prefix << discovery.m_DiscoveryServers.front().guidPrefix;
  EXPECT_EQ(prefix.str(), "44.53.00.5f.45.50.52.4f.53.49.4d.41") << "fast-discovery-server -i 0";
  EXPECT_LE(seconds(discovery.leaseDuration), 1.0);
  EXPECT_TRUE(qos.transport().user_transports.size() == 1 && !qos.transport().use_builtin_transports)
      << "UDP only, as the multicast profile";
}

class BadProfiles : public gaitdds::test::TempDirTest {};

TEST_F(BadProfiles, ABrokenOrMissingFileIsAStartupErrorNamingIt) {
  const auto broken = dir_ / "broken.xml";
  std::ofstream(broken) << "<dds><profiles><data_writer profile_name=\"x\"><qos><deadline>";
  try {
    load_qos_profiles(broken.string());
    FAIL() << "no error";
  } catch (const StartupError& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), broken.string());
  }
  EXPECT_THROW(load_qos_profiles((dir_ / "absent.xml").string()), StartupError);
}

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <gtest/gtest.h>

#include "gaitdds/service/participant_directory.hpp"

namespace {

using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using eprosima::fastrtps::rtps::ParticipantProxyData;
using gaitdds::service::is_participant_of_service;
using gaitdds::service::ParticipantDirectory;

ParticipantProxyData participant(std::uint8_t prefix_byte, const std::string& name) {
  ParticipantProxyData data{eprosima::fastrtps::rtps::RTPSParticipantAllocationAttributes{}};
  data.m_guid.guidPrefix.value[0] = prefix_byte;
  data.m_participantName = name;
  return data;
}

void report(ParticipantDirectory& directory, const ParticipantProxyData& data,
            ParticipantDiscoveryInfo::DISCOVERY_STATUS status) {
  ParticipantDiscoveryInfo info(data);
  info.status = status;
  directory.on_participant_discovery(nullptr, std::move(info));
}

GUID_t writer_of(std::uint8_t prefix_byte) {
  GUID_t writer;
  writer.guidPrefix.value[0] = prefix_byte;
  writer.entityId.value[3] = 0x03;
  return writer;
}

}  // namespace

TEST(ParticipantDirectory, NamesAWritersParticipantWhileItIsDiscovered) {
  ParticipantDirectory directory;
  const auto estimator = participant(7, "gaitdds estimator@companion");
  EXPECT_FALSE(directory.name_of(writer_of(7)).has_value());
  report(directory, estimator, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(directory.name_of(writer_of(7)), "gaitdds estimator@companion");
  EXPECT_FALSE(directory.name_of(writer_of(8)).has_value());
  report(directory, estimator, ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  EXPECT_FALSE(directory.name_of(writer_of(7)).has_value());
}

TEST(ParticipantDirectory, TellsAServicesParticipantsByName) {
  EXPECT_TRUE(is_participant_of_service("gaitdds estimator@companion", "estimator"));
  EXPECT_FALSE(is_participant_of_service("gaitdds estimator@", "estimator"));
  EXPECT_FALSE(is_participant_of_service("gaitdds estimator2@host", "estimator"));
  EXPECT_FALSE(is_participant_of_service("forger", "estimator"));
  EXPECT_FALSE(is_participant_of_service("gaitdds classifier@host", "estimator"));
}

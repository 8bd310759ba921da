#include "gaitdds/service/participant_directory.hpp"

namespace gaitdds::service {

using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;

std::optional<std::string> ParticipantDirectory::name_of(const eprosima::fastrtps::rtps::GUID_t& endpoint) const {
  std::lock_guard lock(mutex_);
  const auto found = names_.find(endpoint.guidPrefix);
  if (found == names_.end()) {
    return std::nullopt;
  }
  return found->second;
}

void ParticipantDirectory::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                                    ParticipantDiscoveryInfo&& info) {
  std::lock_guard lock(mutex_);
  switch (info.status) {
    case ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
    case ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT:
      names_[info.info.m_guid.guidPrefix] = info.info.m_participantName.to_string();
      break;
    case ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
      names_.erase(info.info.m_guid.guidPrefix);
      break;
  }
}

bool is_participant_of_service(const std::string& participant_name, const std::string& service) {
  const std::string prefix = "gaitdds " + service + "@";
  return participant_name.size() > prefix.size() && participant_name.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace gaitdds::service

#pragma once

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace gaitdds::service {

// The names of the participants this one has discovered (and, with DDS
// Security, authenticated), by GUID prefix: which service a writer belongs
// to. Filled by Fast DDS's discovery thread as the participant's listener.
class ParticipantDirectory : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // The name of the participant that owns `endpoint` ("gaitdds estimator@host"), if discovered.
  [[nodiscard]] std::optional<std::string> name_of(const eprosima::fastrtps::rtps::GUID_t& endpoint) const;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> names_;
};

// True when `participant_name` is how named_participant() names `service`
// ("gaitdds <service>@<host>", any host).
[[nodiscard]] bool is_participant_of_service(const std::string& participant_name, const std::string& service);

}  // namespace gaitdds::service

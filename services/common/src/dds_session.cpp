#include "gaitdds/service/dds_session.hpp"

#include "gaitdds/service/host_clock.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <filesystem>

namespace gaitdds::service {

DdsOptions named_participant(DdsOptions options, const std::string& service_name) {
  options.participant_name = "gaitdds " + service_name + "@" + host_name();
  return options;
}

void load_qos_profiles(const std::string& profiles_file) {
  if (!std::filesystem::is_regular_file(profiles_file)) {
    throw StartupError(profiles_file + ": QoS profiles file not found");
  }
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(profiles_file) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw StartupError(profiles_file + ": Fast DDS rejected the XML profiles (see the Fast DDS log line above)");
  }
}

DdsSession::DdsSession(const DdsOptions& options) {
  if (!options.profiles_file.empty()) {
    load_qos_profiles(options.profiles_file);
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (options.profiles_file.empty()) {
      throw StartupError("dds.participant_profile: '" + options.participant_profile +
                         "' not found: set dds.profiles_file or FASTRTPS_DEFAULT_PROFILES_FILE to deploy/qos/"
                         "gaitdds_profiles.xml");
    }
    throw StartupError(options.profiles_file + ": dds.participant_profile: no participant profile '" +
                       options.participant_profile + "' in it");
  }
  if (!options.participant_name.empty()) {
    qos.name(options.participant_name);
  }
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(options.domain_id), qos);
  if (participant_ == nullptr) {
    throw DdsError("cannot create a DDS participant on domain " + std::to_string(options.domain_id));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw DdsError("cannot create a DDS publisher/subscriber");
  }
}

DdsSession::~DdsSession() {
  if (participant_ == nullptr) {
    return;
  }
  // Writers and readers belong to their owners, who must be gone by now.
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* DdsSession::create_topic(const std::string& name, fdds::TypeSupport& type) {
  if (type.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
      participant_->find_type(type.get_type_name()).empty()) {
    throw DdsError("cannot register DDS type " + type.get_type_name());
  }
  fdds::Topic* topic = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw DdsError("cannot create DDS topic " + name);
  }
  topics_.emplace(name, topic);
  return topic;
}

}  // namespace gaitdds::service

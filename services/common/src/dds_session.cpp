#include "gaitdds/service/dds_session.hpp"

#include "gaitdds/service/dds_security.hpp"
#include "gaitdds/service/host_clock.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>

namespace gaitdds::service {

DdsOptions named_participant(DdsOptions options, const std::string& service_name) {
  options.participant_name = "gaitdds " + service_name + "@" + host_name();
  options.security_role = service_name;
  return options;
}

namespace {

// The secure profile and the security folder go together: either alone is a
// configuration mistake, and running insecure is said at every start.
void configure_security(const DdsOptions& options, fdds::DomainParticipantQos& qos) {
  const bool secure_profile = has_security_plugins(qos);
  if (options.security_dir.empty()) {
    if (secure_profile) {
      throw StartupError("dds.participant_profile: '" + options.participant_profile +
                         "' is a DDS Security profile: set dds.security_dir (or --security-dir)");
    }
    spdlog::warn(
        "DDS Security is OFF: any program on this network can read every gait sample and estimate "
        "and publish estimates that reach the prosthesis (development only; docs/security.md)");
    return;
  }
  if (!secure_profile) {
    throw StartupError("dds.security_dir is set but participant profile '" + options.participant_profile +
                       "' loads no DDS Security plugins: use gaitdds_participant_secure (docs/security.md)");
  }
  const SecurityFiles files = SecurityFiles::in(options.security_dir, options.security_role);
  check_security_files(files);
  add_security_files(qos, files);
  spdlog::info("DDS Security on: identity {}, permissions {}", files.identity_certificate.string(),
               files.permissions.string());
}

}  // namespace

std::string guid_text(const fdds::InstanceHandle_t& handle) {
  const std::uint8_t* b = handle.value;
  char text[64];
  std::snprintf(text, sizeof text, "%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x.%02x|%x.%x.%x.%x", b[0],
                b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8], b[9], b[10], b[11], b[12], b[13], b[14], b[15]);
  return text;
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
  configure_security(options, qos);
  // Discovery callbacks only: every entity has its own listener.
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(options.domain_id), qos, &directory_,
                                             fdds::StatusMask::none());
  if (participant_ == nullptr && !options.security_dir.empty()) {
    throw StartupError(options.security_dir + ": Fast DDS refused the DDS Security files of role '" +
                       options.security_role + "' (see the Fast DDS log line above)");
  }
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

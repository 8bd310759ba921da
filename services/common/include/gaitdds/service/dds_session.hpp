#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "gaitdds/service/participant_directory.hpp"

namespace gaitdds::service {

namespace fdds = eprosima::fastdds::dds;

// A service cannot start: bad configuration, a missing QoS profile, a model
// that does not fit. One line naming the file and field.
class StartupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Fast DDS refused to create an entity the configuration is fine for (no
// network yet, out of resources): a runtime failure, worth a restart.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DdsOptions {
  std::string profiles_file;  // Fast DDS XML; empty = FASTRTPS_DEFAULT_PROFILES_FILE or built-in defaults
  int domain_id = 0;
  std::string participant_profile = "gaitdds_participant";
  std::string participant_name;  // shown by discovery tools, e.g. "gaitdds estimator@host"
  // DDS Security (docs/security.md): the folder of make-identities.sh and the
  // role whose identity to use; empty = no security, which is logged loudly.
  std::string security_dir;
  std::string security_role;
};

// A writer's or reader's GUID as Fast DDS tools print it ("01.0f.…|0.0.1.3").
[[nodiscard]] std::string guid_text(const fdds::InstanceHandle_t& handle);

// Loads a profiles file into the process-wide Fast DDS factory; throws
// StartupError naming the file when Fast DDS rejects it (Fast DDS itself
// only logs the problem).
void load_qos_profiles(const std::string& profiles_file);

// `options` with the participant named "gaitdds <service>@<host>", as
// discovery tools show it, and the service's security role.
[[nodiscard]] DdsOptions named_participant(DdsOptions options, const std::string& service_name);

// One DomainParticipant with one publisher and one subscriber, and the
// topics the service uses. With a security folder the participant profile
// must be a secure one (its plugins in the XML, the files from the folder,
// checked first); without, a warning says that anyone can read and forge. Writers and readers are created from named
// XML profiles: QoS live in deploy/qos, never in code.
class DdsSession {
 public:
  explicit DdsSession(const DdsOptions& options);
  ~DdsSession();
  DdsSession(const DdsSession&) = delete;
  DdsSession& operator=(const DdsSession&) = delete;

  // Registers PubSubType once and creates (or returns) the topic.
  template <typename PubSubType>
  fdds::Topic* topic(const std::string& name) {
    auto found = topics_.find(name);
    if (found != topics_.end()) {
      return found->second;
    }
    fdds::TypeSupport type(new PubSubType());
    return create_topic(name, type);
  }

  [[nodiscard]] fdds::DomainParticipant& participant() { return *participant_; }
  [[nodiscard]] fdds::Publisher& publisher() { return *publisher_; }
  [[nodiscard]] fdds::Subscriber& subscriber() { return *subscriber_; }
  // The name of the participant an endpoint (e.g. a sample's writer) belongs to.
  [[nodiscard]] std::optional<std::string> participant_name_of(const eprosima::fastrtps::rtps::GUID_t& endpoint) const {
    return directory_.name_of(endpoint);
  }

 private:
  fdds::Topic* create_topic(const std::string& name, fdds::TypeSupport& type);

  ParticipantDirectory directory_;  // outlives participant_, whose listener it is
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, fdds::Topic*> topics_;
};

}  // namespace gaitdds::service

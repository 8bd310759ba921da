#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <filesystem>
#include <string>

namespace gaitdds::service {

// The DDS Security files of one role in a folder made by
// deploy/security/make-identities.sh (docs/security.md):
// DIR/{identity_ca,permissions_ca}.pem, DIR/governance.p7s and
// DIR/ROLE/{identity.pem,identity.key,permissions.p7s}.
struct SecurityFiles {
  std::filesystem::path identity_ca;
  std::filesystem::path identity_certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;
  std::filesystem::path permissions;

  [[nodiscard]] static SecurityFiles in(const std::filesystem::path& dir, const std::string& role);
};

// What Fast DDS would refuse later with a log line that names no file:
// checked at start so that the service exits with one line naming it.
// Throws StartupError for a missing or unreadable file, a certificate not
// issued by the identity CA or outside its validity, a key that is not the
// certificate's, and a governance or permissions document whose signature
// the permissions CA does not verify (signed by another CA or edited after
// signing) or whose validity has ended.
void check_security_files(const SecurityFiles& files);

// True when the participant profile loads Fast DDS's authentication, access
// control and cryptography plugins (gaitdds_participant_secure does).
[[nodiscard]] bool has_security_plugins(const eprosima::fastdds::dds::DomainParticipantQos& qos);

// Adds the files to a secure profile's participant QoS.
void add_security_files(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files);

}  // namespace gaitdds::service

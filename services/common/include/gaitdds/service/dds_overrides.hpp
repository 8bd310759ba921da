#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "gaitdds/service/service_config.hpp"

namespace gaitdds::service {

// Command-line overrides of the YAML's dds: section, the same for every
// service. deploy/launch.sh uses them to switch a whole role to discovery
// through a server, or to security, without copying its configuration files.
struct DdsOverrides {
  std::string profiles_file;
  std::string participant_profile;
  std::string security_dir;

  void add_options(CLI::App& app) {
    app.add_option("--profiles-file", profiles_file, "Fast DDS XML profiles (overrides dds.profiles_file)");
    app.add_option("--participant-profile", participant_profile,
                   "participant profile in that file (overrides dds.participant_profile; docs/qos.md)");
    app.add_option("--security-dir", security_dir,
                   "DDS Security identities from deploy/security/make-identities.sh (overrides dds.security_dir; "
                   "docs/security.md)");
  }
  void apply(CommonServiceConfig& config) const {
    if (!profiles_file.empty()) {
      config.dds.profiles_file = profiles_file;
    }
    if (!participant_profile.empty()) {
      config.dds.participant_profile = participant_profile;
    }
    if (!security_dir.empty()) {
      config.dds.security_dir = security_dir;
    }
  }
};

}  // namespace gaitdds::service

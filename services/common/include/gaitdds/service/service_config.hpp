#pragma once

#include <chrono>
#include <set>
#include <stdexcept>
#include <string>

#include "gaitdds/core/io/yaml_config.hpp"
#include "gaitdds/core/online/estimate_checks.hpp"
#include "gaitdds/service/dds_session.hpp"

namespace gaitdds::service {

// The part of every service's YAML file that is the same for all of them:
//   dds: {profiles_file: ..., domain_id: 0}
//   log_level: info            # trace, debug, info, warn, error
//   status_period_ms: 1000
struct CommonServiceConfig {
  DdsOptions dds;
  std::string log_level = "info";
  std::chrono::milliseconds status_period{1000};
};

// The top-level field names CommonServiceConfig reads, for reject_unknown().
[[nodiscard]] std::set<std::string> common_config_fields();
// Throws core::io::ConfigError naming the file and field (an unknown log_level too).
[[nodiscard]] CommonServiceConfig read_common_config(const core::io::YamlConfigReader& root);
// A validate() of a settings struct threw "<field>: <problem>": the same as
// a ConfigError naming the file and <section>.<field>.
[[noreturn]] void fail_field(const core::io::YamlConfigReader& section, const std::invalid_argument& rule);

// Runs the settings' own validate() on what `section` set; a rule they break
// becomes the one-line error naming the file and field (fail_field).
template <typename Settings>
void validate_section(const core::io::YamlConfigReader& section, const Settings& settings) {
  try {
    settings.validate();
  } catch (const std::invalid_argument& e) {
    fail_field(section, e);
  }
}
// The optional section `estimate_checks:` (docs/safety.md) into `bounds`;
// throws core::io::ConfigError naming the file and the field out of bounds.
void read_estimate_checks(const core::io::YamlConfigReader& root, core::online::EstimateBounds& bounds);
// Applies the (already validated) log_level to spdlog.
void apply_log_level(const CommonServiceConfig& config);

}  // namespace gaitdds::service

#include "gaitdds/service/service_config.hpp"

#include <spdlog/spdlog.h>

namespace gaitdds::service {

std::set<std::string> common_config_fields() { return {"dds", "log_level", "status_period_ms"}; }

CommonServiceConfig read_common_config(const core::io::YamlConfigReader& root) {
  CommonServiceConfig config;
  if (const auto dds = root.optional_section("dds")) {
    dds->reject_unknown({"profiles_file", "domain_id", "participant_profile", "security_dir"});
    if (dds->has("profiles_file")) {
      config.dds.profiles_file = dds->path_field("profiles_file").string();
    }
    dds->optional("domain_id", config.dds.domain_id);
    if (config.dds.domain_id < 0 || config.dds.domain_id > 232) {
      dds->fail("domain_id", "must be 0..232");
    }
    dds->optional("participant_profile", config.dds.participant_profile);
    if (dds->has("security_dir")) {
      config.dds.security_dir = dds->path_field("security_dir").string();
    }
  }
  root.optional("log_level", config.log_level);
  if (spdlog::level::from_str(config.log_level) == spdlog::level::off && config.log_level != "off") {
    root.fail("log_level", "must be trace, debug, info, warn, error or off, got '" + config.log_level + "'");
  }
  int period_ms = static_cast<int>(config.status_period.count());
  root.optional("status_period_ms", period_ms);
  if (period_ms < 10) {
    root.fail("status_period_ms", "must be >= 10");
  }
  config.status_period = std::chrono::milliseconds(period_ms);
  return config;
}

void read_estimate_checks(const core::io::YamlConfigReader& root, core::online::EstimateBounds& bounds) {
  const auto section = root.optional_section("estimate_checks");
  if (!section) {
    return;
  }
  section->reject_unknown({"phase_vector_norm_min", "phase_vector_norm_max", "slope_limit_deg",
                           "probability_sum_tolerance", "min_top_probability", "disagreement_slope_deg",
                           "level_walking_max_slope_deg"});
  section->optional("phase_vector_norm_min", bounds.phase_vector_norm_min);
  section->optional("phase_vector_norm_max", bounds.phase_vector_norm_max);
  section->optional("slope_limit_deg", bounds.slope_limit_deg);
  section->optional("probability_sum_tolerance", bounds.probability_sum_tolerance);
  section->optional("min_top_probability", bounds.min_top_probability);
  section->optional("disagreement_slope_deg", bounds.disagreement_slope_deg);
  section->optional("level_walking_max_slope_deg", bounds.level_walking_max_slope_deg);
  validate_section(*section, bounds);
}

void fail_field(const core::io::YamlConfigReader& section, const std::invalid_argument& rule) {
  const std::string text = rule.what();
  const auto colon = text.find(": ");
  if (colon == std::string::npos) {
    section.fail("", text);
  }
  section.fail(text.substr(0, colon), text.substr(colon + 2));
}

void apply_log_level(const CommonServiceConfig& config) {
  spdlog::set_level(spdlog::level::from_str(config.log_level));
}

}  // namespace gaitdds::service

#pragma once

#include <filesystem>

#include "gaitdds/live_view/foxglove_server.hpp"
#include "gaitdds/service/service_config.hpp"

namespace gaitdds::live_view {

struct LiveViewConfig {
  service::CommonServiceConfig common;
  ServerOptions server;
};

// Throws core::io::ConfigError "<file>: <field>: <problem>".
[[nodiscard]] LiveViewConfig load_live_view_config(const std::filesystem::path& path);

}  // namespace gaitdds::live_view

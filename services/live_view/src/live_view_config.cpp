#include "gaitdds/live_view/live_view_config.hpp"

#include <cmath>
#include <set>

namespace gaitdds::live_view {

LiveViewConfig load_live_view_config(const std::filesystem::path& path) {
  const auto root = core::io::YamlConfigReader::load_file(path);
  std::set<std::string> known = service::common_config_fields();
  known.insert({"server", "client_limits"});
  root.reject_unknown(known);
  LiveViewConfig config;
  config.common = service::read_common_config(root);
  ServerOptions& server = config.server;
  server.web_dir = path.parent_path() / "../../services/live_view/web";
  if (const auto section = root.optional_section("server")) {
    section->reject_unknown({"bind_address", "port", "token", "web_dir", "max_clients"});
    section->optional("bind_address", server.bind_address);
    int port = server.port;
    section->optional("port", port);
    if (port < 0 || port > 65535) {
      section->fail("port", "must be in [0, 65535] (0: any free port, logged at start)");
    }
    server.port = static_cast<std::uint16_t>(port);
    section->optional("token", server.token);
    if (section->has("web_dir")) {
      server.web_dir = section->path_field("web_dir");
    }
    int max_clients = static_cast<int>(server.max_clients);
    section->optional("max_clients", max_clients);
    server.max_clients = static_cast<std::size_t>(std::max(max_clients, 0));
    service::validate_section(*section, server);
  }
  if (const auto section = root.optional_section("client_limits")) {
    section->reject_unknown({"queue_messages", "max_rate_hz", "slow_client_timeout_s", "socket_buffer_kb"});
    ClientLimits& limits = server.limits;
    int queue_messages = static_cast<int>(limits.queue_messages);
    section->optional("queue_messages", queue_messages);
    limits.queue_messages = static_cast<std::size_t>(std::max(queue_messages, 0));
    section->optional("max_rate_hz", limits.max_rate_hz);
    double timeout_s = static_cast<double>(limits.slow_client_timeout_ns) / 1e9;
    section->optional("slow_client_timeout_s", timeout_s);
    limits.slow_client_timeout_ns = std::isfinite(timeout_s) ? static_cast<std::int64_t>(timeout_s * 1e9) : 0;
    int socket_buffer_kb = static_cast<int>(limits.socket_buffer_bytes / 1024);
    section->optional("socket_buffer_kb", socket_buffer_kb);
    limits.socket_buffer_bytes = static_cast<std::size_t>(std::max(socket_buffer_kb, 0)) * 1024;
    service::validate_section(*section, limits);
  }
  return config;
}

}  // namespace gaitdds::live_view

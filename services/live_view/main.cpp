// live_view: every gaitdds topic, live, for Foxglove and the built-in page (docs/live-view.md).
#include "gaitdds/live_view/live_view.hpp"
#include "gaitdds/service/service_main.hpp"

int main(int argc, char** argv) {
  using namespace gaitdds;
  service::ServiceMain main_program(
      "live_view",
      "live_view: serves every gaitdds topic over the Foxglove WebSocket protocol (foxglove.websocket.v1, OMG IDL "
      "schemas, CDR messages) and a built-in page with live plots, on one port; it only subscribes",
      "YAML configuration (deploy/config/live_view.yaml; docs/live-view.md)");
  int port = -1;
  main_program.app().add_option("-p,--port", port, "TCP port (overrides server.port)")->check(CLI::Range(0, 65535));
  return main_program.run(argc, argv, [&](const service::ServiceContext& context) {
    auto config = live_view::load_live_view_config(context.config_path);
    context.apply_common(config.common);
    if (port >= 0) {
      config.server.port = static_cast<std::uint16_t>(port);
    }
    live_view::LiveView live_view(config);
    live_view.run(context.shutdown);
  });
}

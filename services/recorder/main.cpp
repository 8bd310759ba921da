// recorder: every gaitdds topic → MCAP files that open in Foxglove (docs/recorder.md).
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "gaitdds/recorder/recorder.hpp"
#include "gaitdds/service/dds_overrides.hpp"

int main(int argc, char** argv) {
  gaitdds::service::ShutdownSignal shutdown;  // first: every later thread inherits the blocked signals
  CLI::App app{
      "recorder: records every gaitdds topic (reliable, deep history) into MCAP files with OMG IDL schemas and CDR "
      "messages, flushed every 100 ms, rotated by size and age"};
  std::string config_path;
  app.add_option("-c,--config", config_path, "YAML configuration (deploy/config/recorder.yaml; docs/recorder.md)")
      ->required();
  std::string output_dir;
  app.add_option("-o,--output-dir", output_dir, "folder for the recordings (overrides files.output_dir)");
  gaitdds::service::DdsOverrides dds_overrides;
  dds_overrides.add_options(app);
  CLI11_PARSE(app, argc, argv);
  spdlog::set_pattern("%Y-%m-%d %H:%M:%S.%e recorder %^%l%$: %v");
  try {
    auto config = gaitdds::recorder::load_recorder_config(config_path);
    dds_overrides.apply(config.common);
    gaitdds::service::apply_log_level(config.common);
    if (!output_dir.empty()) {
      config.files.output_dir = output_dir;
    }
    gaitdds::recorder::Recorder recorder(config);
    recorder.run(shutdown);
    spdlog::info("stopping on signal {}", shutdown.signal_number());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 0;
}

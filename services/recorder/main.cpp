// recorder: every gaitdds topic → MCAP files that open in Foxglove (docs/recorder.md).
#include "gaitdds/recorder/recorder.hpp"
#include "gaitdds/service/service_main.hpp"

int main(int argc, char** argv) {
  using namespace gaitdds;
  service::ServiceMain main_program(
      "recorder",
      "recorder: records every gaitdds topic (reliable, deep history) into MCAP files with OMG IDL schemas and CDR "
      "messages, flushed every 100 ms, rotated by size and age",
      "YAML configuration (deploy/config/recorder.yaml; docs/recorder.md)");
  std::string output_dir;
  main_program.app().add_option("-o,--output-dir", output_dir,
                                "folder for the recordings (overrides files.output_dir)");
  return main_program.run(argc, argv, [&](const service::ServiceContext& context) {
    auto config = recorder::load_recorder_config(context.config_path);
    context.apply_common(config.common);
    if (!output_dir.empty()) {
      config.files.output_dir = output_dir;
    }
    recorder::Recorder recorder(config);
    recorder.run(context.shutdown);
  });
}

#pragma once

#include <spdlog/spdlog.h>

#include <string>

#include "gaitdds/service/inference_service.hpp"
#include "gaitdds/service/service_main.hpp"

namespace gaitdds::service {

// main() of the estimator and the classifier: the service skeleton, the
// calibration options, the checked model, then run until SIGINT/SIGTERM. A
// SIGHUP reloads the model the configuration file names now (checked as at
// start); a model that is refused leaves the running one answering.
template <typename Output>
int run_inference_service(int argc, char** argv, const std::string& description) {
  ServiceMain main_program(Output::kServiceName, description,
                           "YAML configuration (deploy/config/*.yaml; docs/services.md)");
  bool recalibrate = false;
  std::string calibration_file;
  main_program.app().add_flag("--recalibrate", recalibrate,
                              "ignore the calibration file and calibrate every device online from its first level "
                              "walking");
  main_program.app().add_option("--calibration-file", calibration_file,
                                "per-device normalisation: loaded at start, online results saved (overrides "
                                "calibration.file)");
  return main_program.run(argc, argv, [&](const ServiceContext& context) {
    InferenceServiceConfig config = load_inference_config(context.config_path);
    context.apply_common(config.common);
    config.recalibrate = recalibrate;
    if (!calibration_file.empty()) {
      config.calibration_file = calibration_file;
    }
    core::model::Model model = load_checked_model(config, Output::kModelKind);
    spdlog::info("model {} ({}), {} inputs, config {}", model.model_id, config.model_path.string(),
                 model.features.network_input_size(), context.config_path);
    InferenceService<Output> service(config, std::move(model));
    spdlog::info("running: {} → {}", topics::kImu, Output::kTopic);
    context.wait_for_shutdown([&] {
      try {
        core::model::Model reloaded =
            load_checked_model(load_inference_config(context.config_path), Output::kModelKind);
        const std::string id = reloaded.model_id;
        service.replace_model(std::move(reloaded));
        spdlog::info("SIGHUP: model {} answers from now on ({})", id, context.config_path);
      } catch (const std::exception& e) {
        spdlog::error("SIGHUP: model not reloaded, {} still answers: {}", service.model_id(), e.what());
      }
    });
  });
}

}  // namespace gaitdds::service

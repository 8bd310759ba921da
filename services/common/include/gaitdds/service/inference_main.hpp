#pragma once

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <string>

#include "gaitdds/service/dds_overrides.hpp"
#include "gaitdds/service/inference_service.hpp"
#include "gaitdds/service/shutdown_signal.hpp"

namespace gaitdds::service {

// main() of the estimator and the classifier: options, configuration, model,
// then run until SIGINT/SIGTERM. Exit 0 on a clean stop, 2 on a startup error.
template <typename Output>
int run_inference_service(int argc, char** argv, const std::string& description) {
  ShutdownSignal shutdown;  // first: every later thread inherits the blocked signals
  CLI::App app{description};
  std::string config_path;
  bool recalibrate = false;
  std::string calibration_file;
  app.add_option("-c,--config", config_path, "YAML configuration (deploy/config/*.yaml; docs/services.md)")->required();
  app.add_flag("--recalibrate", recalibrate,
               "ignore the calibration file and calibrate every device online from its first level walking");
  app.add_option("--calibration-file", calibration_file,
                 "per-device normalisation: loaded at start, online results saved (overrides calibration.file)");
  DdsOverrides dds_overrides;
  dds_overrides.add_options(app);
  CLI11_PARSE(app, argc, argv);
  spdlog::set_pattern(std::string("%Y-%m-%d %H:%M:%S.%e ") + Output::kServiceName + " %^%l%$: %v");

  try {
    InferenceServiceConfig config = load_inference_config(config_path);
    dds_overrides.apply(config.common);
    config.recalibrate = recalibrate;
    if (!calibration_file.empty()) {
      config.calibration_file = calibration_file;
    }
    apply_log_level(config.common);
    core::model::Model model = load_checked_model(config, Output::kModelKind);
    spdlog::info("model {} ({}), {} inputs, config {}", model.model_id, config.model_path.string(),
                 model.features.network_input_size(), config_path);
    InferenceService<Output> service(std::move(config), std::move(model));
    spdlog::info("running: {} → {}", topics::kImu, Output::kTopic);
    while (!shutdown.wait_for(std::chrono::milliseconds(1000))) {
    }
    spdlog::info("stopping on signal {}", shutdown.signal_number());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 0;
}

}  // namespace gaitdds::service

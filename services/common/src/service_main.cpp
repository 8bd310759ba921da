#include "gaitdds/service/service_main.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <exception>

namespace gaitdds::service {

void ServiceContext::apply_common(CommonServiceConfig& common) const {
  dds_overrides.apply(common);
  apply_log_level(common);
}

void ServiceContext::wait_for_shutdown() const {
  while (!shutdown.wait_for(std::chrono::milliseconds(1000))) {
  }
}

ServiceMain::ServiceMain(std::string name, const std::string& description, const std::string& config_help)
    : name_(std::move(name)), app_(description) {
  app_.add_option("-c,--config", config_path_, config_help)->required();
  dds_overrides_.add_options(app_);
}

int ServiceMain::run(int argc, char** argv, const std::function<void(const ServiceContext&)>& body) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app_.exit(e) == 0 ? kExitClean : kExitStartupError;  // --help is not an error
  }
  spdlog::set_pattern("%Y-%m-%d %H:%M:%S.%e " + name_ + " %^%l%$: %v");
  try {
    body(ServiceContext{config_path_, shutdown_, dds_overrides_});
    spdlog::info("stopping on signal {}", shutdown_.signal_number());
  } catch (const StartupError& e) {
    spdlog::error("{}", e.what());
    return kExitStartupError;
  } catch (const core::io::ConfigError& e) {
    spdlog::error("{}", e.what());
    return kExitStartupError;
  } catch (const std::exception& e) {
    spdlog::error("runtime failure: {}", e.what());
    return kExitRuntimeFailure;
  }
  return kExitClean;
}

}  // namespace gaitdds::service

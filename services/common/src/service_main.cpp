#include "gaitdds/service/service_main.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <optional>
#include <thread>

namespace gaitdds::service {

namespace {

constexpr const char* kInjectFailureVariable = "GAITDDS_INJECT_RUNTIME_FAILURE_AFTER_S";

// Fault injection for the supervision tests: the variable's seconds, if set.
std::optional<double> injected_failure_delay_s() {
  const char* text = std::getenv(kInjectFailureVariable);
  if (text == nullptr) {
    return std::nullopt;
  }
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(seconds > 0.0 && seconds <= 3600.0)) {
    throw StartupError(std::string(kInjectFailureVariable) + ": must be seconds in (0, 3600], got '" + text + "'");
  }
  return seconds;
}

// Stops the service as a runtime failure would, unless it stopped first.
class InjectedFailure {
 public:
  InjectedFailure(ShutdownSignal& shutdown, double delay_s)
      : thread_([this, &shutdown, delay_s](const std::stop_token& abandoned) {
          const auto due = std::chrono::steady_clock::now() + std::chrono::duration<double>(delay_s);
          while (std::chrono::steady_clock::now() < due) {
            if (abandoned.stop_requested() || shutdown.wait_for(std::chrono::milliseconds(50))) {
              return;
            }
          }
          fired_ = true;
          shutdown.request();
        }) {}
  [[nodiscard]] bool fired() const { return fired_; }

 private:
  std::atomic<bool> fired_{false};
  std::jthread thread_;  // last: stopped and joined before fired_ goes
};

}  // namespace

void ServiceContext::apply_common(CommonServiceConfig& common) const {
  dds_overrides.apply(common);
  apply_log_level(common);
}

void ServiceContext::wait_for_shutdown(const std::function<void()>& on_reload) const {
  if (on_reload) {
    shutdown.accepts_reload();
  }
  std::uint64_t handled = shutdown.reload_requests();
  while (!shutdown.requested()) {
    shutdown.wait_for_stop_or_reload(std::chrono::milliseconds(1000), handled);
    const std::uint64_t received = shutdown.reload_requests();
    if (received != handled && !shutdown.requested() && on_reload) {
      on_reload();
    }
    handled = received;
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
    std::optional<InjectedFailure> injected;
    if (const std::optional<double> delay_s = injected_failure_delay_s()) {
      spdlog::warn("{}={}: this run will stop as a runtime failure (a supervision test)", kInjectFailureVariable,
                   *delay_s);
      injected.emplace(shutdown_, *delay_s);
    }
    body(ServiceContext{config_path_, shutdown_, dds_overrides_});
    if (injected && injected->fired()) {
      spdlog::error("runtime failure: injected by {}", kInjectFailureVariable);
      return kExitRuntimeFailure;
    }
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

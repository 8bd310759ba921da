#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "gaitdds/service/dds_overrides.hpp"
#include "gaitdds/service/service_config.hpp"
#include "gaitdds/service/shutdown_signal.hpp"

namespace gaitdds::service {

// Exit codes of every service (docs/services.md#exit-codes).
inline constexpr int kExitClean = 0;           // stopped by SIGINT/SIGTERM
inline constexpr int kExitRuntimeFailure = 1;  // a fault at run time: the launcher and systemd restart the service
inline constexpr int kExitStartupError = 2;    // the command line, a configuration, QoS or model file was refused:
                                               // restarting cannot help, so nobody does

// What a service's body gets from the skeleton.
struct ServiceContext {
  const std::string& config_path;
  ShutdownSignal& shutdown;
  const DdsOverrides& dds_overrides;

  // The command line's DDS overrides, then the log level, on a loaded configuration.
  void apply_common(CommonServiceConfig& common) const;
  // Blocks until SIGINT or SIGTERM; calls `on_reload` (on this thread) for
  // every SIGHUP meanwhile, if given.
  void wait_for_shutdown(const std::function<void()>& on_reload = {}) const;
};

// The part of main() every service shares, in the spirit of PX4's
// ModuleBase: signals blocked before any thread starts, the -c/--config
// option and the DDS overrides, the log pattern with the service's name,
// one error line and exit code 2 for anything the body throws, "stopping on
// signal N" and exit 0 after a clean stop. A service adds its own options
// to app() before run().
class ServiceMain {
 public:
  ServiceMain(std::string name, const std::string& description, const std::string& config_help);

  [[nodiscard]] CLI::App& app() { return app_; }
  int run(int argc, char** argv, const std::function<void(const ServiceContext&)>& body);

 private:
  ShutdownSignal shutdown_;  // first: every later thread inherits the blocked signals
  std::string name_;
  CLI::App app_;
  std::string config_path_;
  DdsOverrides dds_overrides_;
};

}  // namespace gaitdds::service

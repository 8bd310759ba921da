// sensor_bridge: the prosthesis MCU's link ↔ DDS (docs/services.md, docs/mcu-protocol.md).
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "gaitdds/sensor_bridge/sensor_bridge.hpp"
#include "gaitdds/service/dds_overrides.hpp"

int main(int argc, char** argv) {
  gaitdds::service::ShutdownSignal shutdown;  // first: every later thread inherits the blocked signals
  CLI::App app{
      "sensor_bridge: IMU, foot force and mode-button frames from the prosthesis MCU (serial or UDP) → gait/imu, "
      "gait/contact, gait/mode_label; gait/phase + gait/mode → the MCU, marked invalid whenever they are late, "
      "stale or not valid"};
  std::string config_path;
  app.add_option("-c,--config", config_path, "YAML configuration (deploy/config/sensor_bridge.yaml; docs/services.md)")
      ->required();
  std::string serial_device;
  app.add_option("--serial-device", serial_device, "serial device to open (overrides link.serial.device)");
  gaitdds::service::DdsOverrides dds_overrides;
  dds_overrides.add_options(app);
  CLI11_PARSE(app, argc, argv);
  spdlog::set_pattern("%Y-%m-%d %H:%M:%S.%e sensor_bridge %^%l%$: %v");
  try {
    auto config = gaitdds::sensor_bridge::load_bridge_config(config_path);
    dds_overrides.apply(config.common);
    gaitdds::service::apply_log_level(config.common);
    if (!serial_device.empty()) {
      if (!config.serial) {
        throw std::invalid_argument(config_path + ": link: --serial-device given, but the link is udp");
      }
      config.serial->device = serial_device;
    }
    auto link = gaitdds::sensor_bridge::open_link(config);
    for (const auto& d : config.devices) {
      spdlog::info("device {} = {}: {}, ±{} g, ±{} °/s", d.index, d.device_id, d.mounting.describe(),
                   d.ranges.acc_range_g, d.ranges.gyro_range_dps);
    }
    gaitdds::sensor_bridge::SensorBridge bridge(std::move(config), std::move(link));
    bridge.run(shutdown);
    spdlog::info("stopping on signal {}", shutdown.signal_number());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 0;
}

// sensor_bridge: the prosthesis MCU's link ↔ DDS (docs/services.md, docs/mcu-protocol.md).
#include <spdlog/spdlog.h>

#include "gaitdds/sensor_bridge/sensor_bridge.hpp"
#include "gaitdds/service/service_main.hpp"

int main(int argc, char** argv) {
  using namespace gaitdds;
  service::ServiceMain main_program(
      "sensor_bridge",
      "sensor_bridge: IMU, foot force and mode-button frames from the prosthesis MCU (serial or UDP) → gait/imu, "
      "gait/contact, gait/mode_label; gait/phase + gait/mode → the MCU, marked invalid whenever they are late, "
      "stale or not valid",
      "YAML configuration (deploy/config/sensor_bridge.yaml; docs/services.md)");
  std::string serial_device;
  main_program.app().add_option("--serial-device", serial_device,
                                "serial device to open (overrides link.serial.device)");
  return main_program.run(argc, argv, [&](const service::ServiceContext& context) {
    auto config = sensor_bridge::load_bridge_config(context.config_path);
    context.apply_common(config.common);
    if (!serial_device.empty()) {
      if (!config.serial) {
        throw service::StartupError(context.config_path + ": link: --serial-device given, but the link is udp");
      }
      config.serial->device = serial_device;
    }
    auto link = sensor_bridge::open_link(config);
    for (const auto& d : config.devices) {
      spdlog::info("device {} = {}: {}, ±{} g, ±{} °/s", d.index, d.device_id, d.mounting.describe(),
                   d.ranges.acc_range_g, d.ranges.gyro_range_dps);
    }
    sensor_bridge::SensorBridge bridge(std::move(config), std::move(link));
    bridge.run(context.shutdown);
  });
}

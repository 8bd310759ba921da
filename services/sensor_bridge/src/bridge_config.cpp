#include "gaitdds/sensor_bridge/bridge_config.hpp"

#include <gaitdds/msg/gaitdds.h>

#include <cmath>
#include <set>

#include "gaitdds/mcu_link/udp_link.hpp"

namespace gaitdds::sensor_bridge {
namespace {

using core::io::YamlConfigReader;

std::chrono::milliseconds ms_in_range(const YamlConfigReader& section, const std::string& field,
                                      std::chrono::milliseconds fallback, std::chrono::milliseconds max) {
  int value = static_cast<int>(fallback.count());
  section.optional(field, value);
  if (value <= 0 || value > max.count()) {
    section.fail(field, "must be 1.." + std::to_string(max.count()) + " ms, got " + std::to_string(value));
  }
  return std::chrono::milliseconds(value);
}

void check_endpoint(const YamlConfigReader& section, const std::string& field, const std::string& text) {
  try {
    (void)mcu_link::UdpEndpoint::parse(text);
  } catch (const mcu_link::LinkError& e) {
    section.fail(field, e.what());
  }
}

DeviceConfig read_device(const YamlConfigReader& d) {
  d.reject_unknown({"index", "device_id", "mounting", "acc_range_g", "gyro_range_dps", "force_newton_per_count"});
  DeviceConfig device;
  const int index = d.required<int>("index");
  if (index < 0 || index > 255) {
    d.fail("index", "must be 0..255 (one byte in the MCU frames)");
  }
  device.index = static_cast<std::uint8_t>(index);
  device.device_id = d.required<std::string>("device_id");
  if (device.device_id.empty() || device.device_id.size() > 32) {
    d.fail("device_id", "must be 1..32 characters");
  }
  if (const auto m = d.optional_section("mounting")) {
    m->reject_unknown({"anterior", "proximal", "right"});
    try {
      device.mounting = core::signal::MountingConfig::from_text(m->required<std::string>("anterior"),
                                                                m->required<std::string>("proximal"),
                                                                m->required<std::string>("right"));
    } catch (const std::invalid_argument& e) {
      m->fail("", e.what());
    }
  }
  d.optional("acc_range_g", device.ranges.acc_range_g);
  d.optional("gyro_range_dps", device.ranges.gyro_range_dps);
  d.optional("force_newton_per_count", device.force_newton_per_count);
  if (!(device.ranges.acc_range_g > 0.0 && device.ranges.acc_range_g <= 64.0)) {
    d.fail("acc_range_g", "must be in (0, 64]");
  }
  if (!(device.ranges.gyro_range_dps > 0.0 && device.ranges.gyro_range_dps <= 8000.0)) {
    d.fail("gyro_range_dps", "must be in (0, 8000]");
  }
  if (!(device.force_newton_per_count > 0.0)) {
    d.fail("force_newton_per_count", "must be > 0");
  }
  return device;
}

}  // namespace

const DeviceConfig* BridgeConfig::device_by_index(std::uint8_t index) const {
  for (const auto& d : devices) {
    if (d.index == index) {
      return &d;
    }
  }
  return nullptr;
}

const DeviceConfig* BridgeConfig::device_by_id(const std::string& id) const {
  for (const auto& d : devices) {
    if (d.device_id == id) {
      return &d;
    }
  }
  return nullptr;
}

BridgeConfig load_bridge_config(const std::filesystem::path& path) {
  const auto root = YamlConfigReader::load_file(path);
  std::set<std::string> known = service::common_config_fields();
  known.insert({"link", "devices", "downlink", "estimate_checks", "imu_history_s", "batch_topics"});
  root.reject_unknown(known);

  BridgeConfig config;
  config.common = service::read_common_config(root);
  const YamlConfigReader link = root.section("link");
  link.reject_unknown({"serial", "udp", "auth_key_file"});
  if (link.has("auth_key_file")) {
    try {
      config.link_key = mcu_link::load_link_key(link.path_field("auth_key_file"));
    } catch (const mcu_link::LinkKeyError& e) {
      link.fail("auth_key_file", e.what());
    }
  }
  if (const auto serial = link.optional_section("serial")) {
    serial->reject_unknown({"device", "baud_rate"});
    config.serial = SerialLinkConfig{serial->required<std::string>("device"), 921600};
    serial->optional("baud_rate", config.serial->baud_rate);
  }
  if (const auto udp = link.optional_section("udp")) {
    udp->reject_unknown({"listen", "mcu"});
    config.udp = UdpLinkConfig{};
    udp->optional("listen", config.udp->listen);
    if (udp->has("mcu")) {
      config.udp->mcu = udp->required<std::string>("mcu");
    }
    check_endpoint(*udp, "listen", config.udp->listen);
    if (config.udp->mcu) {
      check_endpoint(*udp, "mcu", *config.udp->mcu);
    }
  }
  if (config.serial.has_value() == config.udp.has_value()) {
    link.fail("", "needs exactly one of serial: or udp:");
  }

  std::set<std::uint8_t> indices;
  std::set<std::string> ids;
  for (const YamlConfigReader& d : root.section_list("devices")) {
    DeviceConfig device = read_device(d);
    if (!indices.insert(device.index).second) {
      d.fail("index", "used by two devices");
    }
    if (!ids.insert(device.device_id).second) {
      d.fail("device_id", "'" + device.device_id + "' used by two devices");
    }
    config.devices.push_back(std::move(device));
  }

  service::read_estimate_checks(root, config.estimate_bounds);
  if (const auto downlink = root.optional_section("downlink")) {
    downlink->reject_unknown(
        {"deadline_ms", "max_age_ms", "invalid_repeat_ms", "watchdog_period_ms", "sample_rate_hz"});
    DownlinkTiming& t = config.downlink;
    // Upper bounds in sample periods (5 ms): beyond them a stale estimate
    // could be acted on for longer than a prosthesis controller tolerates.
    t.deadline = ms_in_range(*downlink, "deadline_ms", t.deadline, kMaxDeadline);
    t.max_age = ms_in_range(*downlink, "max_age_ms", t.max_age, kMaxAge);
    t.invalid_repeat = ms_in_range(*downlink, "invalid_repeat_ms", t.invalid_repeat, kMaxInvalidRepeat);
    t.watchdog_period = ms_in_range(*downlink, "watchdog_period_ms", t.watchdog_period, kMaxWatchdogPeriod);
    downlink->optional("sample_rate_hz", t.sample_rate_hz);
    if (!(t.sample_rate_hz >= 50.0 && t.sample_rate_hz <= 2000.0)) {
      downlink->fail("sample_rate_hz", "must be 50..2000 Hz");
    }
    if (t.watchdog_period > t.deadline) {
      downlink->fail("watchdog_period_ms", "must not exceed deadline_ms");
    }
  }
  root.optional("imu_history_s", config.imu_history_s);
  if (!(config.imu_history_s >= 0.0 && config.imu_history_s <= kMaxImuHistoryS)) {
    root.fail("imu_history_s", "must be 0 (none) to 20 s");
  }
  if (config.imu_history_samples() > msg::IMU_HISTORY_MAX_SAMPLES) {
    root.fail("imu_history_s", "more than the 4000 samples gait/imu_history carries at downlink.sample_rate_hz");
  }
  root.optional("batch_topics", config.batch_topics);
  return config;
}

std::size_t BridgeConfig::imu_history_samples() const {
  return static_cast<std::size_t>(std::lround(imu_history_s * downlink.sample_rate_hz));
}

}  // namespace gaitdds::sensor_bridge

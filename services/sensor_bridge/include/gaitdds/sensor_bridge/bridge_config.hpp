#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gaitdds/core/paper_constants.hpp"
#include "gaitdds/core/signal/mounting.hpp"
#include "gaitdds/mcu_link/link_key.hpp"
#include "gaitdds/mcu_link/raw_units.hpp"
#include "gaitdds/service/service_config.hpp"

namespace gaitdds::sensor_bridge {

struct DeviceConfig {
  std::uint8_t index = 0;  // device_index in the MCU's frames
  std::string device_id;   // instance key on every topic, e.g. "left_shank"
  core::signal::MountingConfig mounting;
  mcu_link::SensorRanges ranges;
  double force_newton_per_count = 1.0;  // foot force sensors; 1 = publish raw counts
};

struct SerialLinkConfig {
  std::string device;
  unsigned baud_rate = 921600;
};
struct UdpLinkConfig {
  std::string listen = "0.0.0.0:5600";
  std::optional<std::string> mcu;  // empty: answer whoever sent the last datagram
};

// When the downlink must stop saying "valid" (docs/services.md).
// The largest values a configuration may set (docs/services.md#downlink).
inline constexpr std::chrono::milliseconds kMaxDeadline{50};       // 10 samples
inline constexpr std::chrono::milliseconds kMaxAge{50};            // 10 samples
inline constexpr std::chrono::milliseconds kMaxInvalidRepeat{20};  // 4 samples
inline constexpr std::chrono::milliseconds kMaxWatchdogPeriod{5};  // 1 sample
// The estimates' QoS lifespan (estimate_writer profile) must lie in
// [downlink.max_age_ms, kMaxLifespan]: shorter, the writer would no longer
// repair answers the gate still accepts; longer, subscribers with the
// estimate_reader profile could read estimates no controller should act on.
// The bridge's own readers (downlink_reader) have none: the gate judges age
// on the bridge's clock. Checked when the bridge starts.
inline constexpr std::chrono::milliseconds kMaxLifespan{50};  // 10 samples

// A settling estimator needs restart_settle_s (3 s) of walking; a little more
// covers the request's round trip. Longer histories rebuild the filters more
// exactly (docs/reliability.md), up to the message's 4000 samples.
inline constexpr double kDefaultImuHistoryS = 4.0;
inline constexpr double kMaxImuHistoryS = 20.0;

struct DownlinkTiming {
  std::chrono::milliseconds deadline{10};        // no new estimate for this long → invalid
  std::chrono::milliseconds max_age{30};         // source sample older than this when the estimate arrives → invalid
  std::chrono::milliseconds invalid_repeat{5};   // while invalid, repeat the invalid frame this often
  std::chrono::milliseconds watchdog_period{1};  // how often staleness is checked
  double sample_rate_hz = core::paper::kSampleRateHz;  // the models' rate; the MCU's must be within 2 %
};

struct BridgeConfig {
  service::CommonServiceConfig common;
  std::optional<SerialLinkConfig> serial;
  std::optional<UdpLinkConfig> udp;
  std::optional<mcu_link::LinkKey> link_key;  // link.auth_key_file: frames authenticated (protocol version 2)
  std::vector<DeviceConfig> devices;
  DownlinkTiming downlink;
  core::online::EstimateBounds estimate_bounds;  // the gate's own check of every estimate marked valid
  // How much of each device's gait/imu is kept for gait/imu_history (0: none).
  double imu_history_s = kDefaultImuHistoryS;
  // gait/imu_batch instead of gait/imu, answered on gait/phase_batch and
  // gait/mode_batch: for a bridge that serves many devices (docs/topics.md#batches).
  bool batch_topics = false;

  // imu_history_s in samples at the models' rate.
  [[nodiscard]] std::size_t imu_history_samples() const;

  [[nodiscard]] const DeviceConfig* device_by_index(std::uint8_t index) const;
  [[nodiscard]] const DeviceConfig* device_by_id(const std::string& id) const;
};

// Throws core::io::ConfigError ("<file>: <field>: <problem>").
[[nodiscard]] BridgeConfig load_bridge_config(const std::filesystem::path& path);

}  // namespace gaitdds::sensor_bridge

#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

#include "gaitdds/service/service_config.hpp"
#include "gaitdds/service/topic_tap.hpp"

namespace gaitdds::recorder {

// Where and how the recorder writes (deploy/config/recorder.yaml).
struct FileOptions {
  std::filesystem::path output_dir = "recordings";
  std::string file_prefix = "gaitdds";
  std::uint64_t rotate_bytes = 256ULL * 1024 * 1024;  // start a new file after this many bytes
  std::chrono::seconds rotate_after{3600};            // ... or after this long
  std::chrono::milliseconds flush_period{50};         // a crash may lose 100 ms: half of it, for scheduling slack
  std::chrono::milliseconds retry_period{2000};       // after a write error, try a new file this often
};

struct RecorderConfig {
  service::CommonServiceConfig common;
  FileOptions files;
  // streams_from: bundles (gait/imu_bundle, ...: a tenth of a message per
  // sample for the writers) or samples (gait/imu, ... and their batches: for
  // writers that publish no bundles, e.g. another DDS application's).
  service::StreamSource streams = service::StreamSource::kBundles;
};

// Throws core::io::ConfigError "<file>: <field>: <problem>".
[[nodiscard]] RecorderConfig load_recorder_config(const std::filesystem::path& path);

}  // namespace gaitdds::recorder

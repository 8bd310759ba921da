#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "gaitdds/core/io/yaml_config.hpp"
#include "gaitdds/core/signal/feature_config.hpp"
#include "gaitdds/core/signal/normalization.hpp"

namespace gaitdds::core::io {

struct DeviceCalibration {
  signal::NormalizationStats stats;
  std::string source = "file";  // "file", "online" or "offline" (computed by gait-calibrate)
  std::int64_t computed_unix_ns = 0;
};

// The per-device normalisations one setup uses, with the feature
// configuration they were computed under (docs/calibration.md).
struct CalibrationSet {
  signal::FeatureConfig features;
  std::map<std::string, DeviceCalibration> devices;  // by device_id
};

// Throws ConfigError ("<file>: <field>: <problem>") on any problem, including
// statistics that do not validate.
[[nodiscard]] CalibrationSet load_calibration_file(const std::filesystem::path& path);
// Atomic: writes <path>.partial and renames it. Throws ConfigError.
void save_calibration_file(const CalibrationSet& calibration, const std::filesystem::path& path);

// Throws ConfigError naming the first filter setting in which a calibration
// file's features differ from what the model was trained with: its numbers
// would normalise other features than the network expects.
void check_calibration_matches(const CalibrationSet& calibration, const signal::FeatureConfig& model_features,
                               const std::filesystem::path& calibration_path);

}  // namespace gaitdds::core::io

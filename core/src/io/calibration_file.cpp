#include "gaitdds/core/io/calibration_file.hpp"

#include <vector>

#include "gaitdds/core/io/atomic_file.hpp"

namespace gaitdds::core::io {
namespace {

constexpr const char* kFormat = "gaitdds-calibration-1";

signal::FeatureVector feature_vector(const YamlConfigReader& reader, const std::string& field) {
  const auto values = reader.required<std::vector<double>>(field);
  if (values.size() != signal::kFeatureCount) {
    reader.fail(field,
                "needs " + std::to_string(signal::kFeatureCount) + " values, got " + std::to_string(values.size()));
  }
  signal::FeatureVector v{};
  std::copy(values.begin(), values.end(), v.begin());
  return v;
}

void emit_vector(YAML::Emitter& out, const char* key, const signal::FeatureVector& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double x : v) {
    out << x;
  }
  out << YAML::EndSeq;
}

}  // namespace

CalibrationSet load_calibration_file(const std::filesystem::path& path) {
  const YamlConfigReader root = YamlConfigReader::load_file(path);
  root.reject_unknown({"format", "features", "devices"});
  if (root.required<std::string>("format") != kFormat) {
    root.fail("format", std::string("must be ") + kFormat);
  }
  CalibrationSet set;
  const YamlConfigReader features = root.section("features");
  features.reject_unknown({"sample_rate_hz", "lowpass_cutoff_hz", "angle_time_constant_s", "velocity_time_constant_s"});
  set.features.sample_rate_hz = features.required<double>("sample_rate_hz");
  set.features.lowpass_cutoff_hz = features.required<double>("lowpass_cutoff_hz");
  set.features.angle_time_constant_s = features.required<double>("angle_time_constant_s");
  set.features.velocity_time_constant_s = features.required<double>("velocity_time_constant_s");
  for (const YamlConfigReader& device : root.section_list("devices")) {
    device.reject_unknown({"device_id", "source", "samples_used", "computed_unix_ns", "feature_mean", "feature_std"});
    const auto id = device.required<std::string>("device_id");
    DeviceCalibration calibration;
    device.optional("source", calibration.source);
    device.optional("computed_unix_ns", calibration.computed_unix_ns);
    calibration.stats.samples_used = device.required<std::size_t>("samples_used");
    calibration.stats.mean = feature_vector(device, "feature_mean");
    calibration.stats.std = feature_vector(device, "feature_std");
    try {
      calibration.stats.validate();
    } catch (const signal::NormalizationError& e) {
      device.fail("feature_std", e.what());
    }
    if (!set.devices.emplace(id, calibration).second) {
      device.fail("device_id", "'" + id + "' appears twice");
    }
  }
  return set;
}

void save_calibration_file(const CalibrationSet& calibration, const std::filesystem::path& path) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "features" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sample_rate_hz" << YAML::Value << calibration.features.sample_rate_hz;
  out << YAML::Key << "lowpass_cutoff_hz" << YAML::Value << calibration.features.lowpass_cutoff_hz;
  out << YAML::Key << "angle_time_constant_s" << YAML::Value << calibration.features.angle_time_constant_s;
  out << YAML::Key << "velocity_time_constant_s" << YAML::Value << calibration.features.velocity_time_constant_s;
  out << YAML::EndMap;
  out << YAML::Key << "devices" << YAML::Value << YAML::BeginSeq;
  for (const auto& [id, device] : calibration.devices) {
    out << YAML::BeginMap;
    out << YAML::Key << "device_id" << YAML::Value << id;
    out << YAML::Key << "source" << YAML::Value << device.source;
    out << YAML::Key << "samples_used" << YAML::Value << device.stats.samples_used;
    out << YAML::Key << "computed_unix_ns" << YAML::Value << device.computed_unix_ns;
    emit_vector(out, "feature_mean", device.stats.mean);
    emit_vector(out, "feature_std", device.stats.std);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;

  try {
    write_file_atomically(path, [&](std::ostream& file) {
      file << "# gaitdds per-device feature normalisation (docs/calibration.md)\n" << out.c_str() << "\n";
    });
  } catch (const FileWriteError& e) {
    throw ConfigError(e.what());
  }
}

void check_calibration_matches(const CalibrationSet& calibration, const signal::FeatureConfig& model_features,
                               const std::filesystem::path& calibration_path) {
  const auto check = [&](const char* field, double file_value, double model_value) {
    if (file_value != model_value) {
      throw ConfigError(calibration_path.string() + ": features." + field + ": " + std::to_string(file_value) +
                        " but the model was trained with " + std::to_string(model_value));
    }
  };
  check("sample_rate_hz", calibration.features.sample_rate_hz, model_features.sample_rate_hz);
  check("lowpass_cutoff_hz", calibration.features.lowpass_cutoff_hz, model_features.lowpass_cutoff_hz);
  check("angle_time_constant_s", calibration.features.angle_time_constant_s, model_features.angle_time_constant_s);
  check("velocity_time_constant_s", calibration.features.velocity_time_constant_s,
        model_features.velocity_time_constant_s);
}

}  // namespace gaitdds::core::io

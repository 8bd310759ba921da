#include "gaitdds/service/inference_config.hpp"

#include "gaitdds/core/model/model_file.hpp"

namespace gaitdds::service {

InferenceServiceConfig load_inference_config(const std::filesystem::path& path) {
  const auto root = core::io::YamlConfigReader::load_file(path);
  std::set<std::string> known = common_config_fields();
  known.insert({"model", "devices", "idle_release_s", "mode_smoothing_ms", "slope_smoothing_ms", "features",
                "calibration", "gaps", "standstill", "estimate_checks", "input_limits"});
  root.reject_unknown(known);

  InferenceServiceConfig config;
  config.common = read_common_config(root);
  config.model_path = root.path_field("model");
  read_estimate_checks(root, config.estimate_bounds);
  if (root.has("devices")) {
    for (const auto& id : root.required<std::vector<std::string>>("devices")) {
      if (id.empty() || id.size() > 32) {
        root.fail("devices", "device ids must be 1..32 characters, got '" + id + "'");
      }
      config.devices.insert(id);
    }
  }
  root.optional("idle_release_s", config.idle_release_s);
  if (!(config.idle_release_s == 0.0 || (config.idle_release_s >= 5.0 && config.idle_release_s <= 86400.0))) {
    root.fail("idle_release_s",
              "must be 0 (never release) or 5..86400 s, got " + std::to_string(config.idle_release_s));
  }
  for (const auto& [field, value] : {std::pair{"mode_smoothing_ms", &config.mode_smoothing_ms},
                                     std::pair{"slope_smoothing_ms", &config.slope_smoothing_ms}}) {
    root.optional(field, *value);
    if (!(*value >= 0.0 && *value <= 1000.0)) {
      root.fail(field, "must be 0 (per sample) to 1000 ms, got " + std::to_string(*value));
    }
  }
  core::signal::FeatureConfig& features = config.pipeline.features;
  if (const auto section = root.optional_section("features")) {
    section->reject_unknown({"sample_rate_hz", "lowpass_cutoff_hz", "angle_time_constant_s", "velocity_time_constant_s",
                             "window_length_samples"});
    section->optional("sample_rate_hz", features.sample_rate_hz);
    section->optional("lowpass_cutoff_hz", features.lowpass_cutoff_hz);
    section->optional("angle_time_constant_s", features.angle_time_constant_s);
    section->optional("velocity_time_constant_s", features.velocity_time_constant_s);
    section->optional("window_length_samples", features.window_length_samples);
    try {
      features.validate();
    } catch (const std::invalid_argument& e) {
      section->fail("", e.what());
    }
  }
  if (const auto section = root.optional_section("calibration")) {
    section->reject_unknown({"file", "online", "online_walking_s", "publish", "follow_topic", "follow_from"});
    if (section->has("file")) {
      config.calibration_file = section->path_field("file");
    }
    section->optional("online", config.online_calibration);
    section->optional("online_walking_s", config.pipeline.online_calibration_walking_s);
    if (!(config.pipeline.online_calibration_walking_s >= 2.0)) {
      section->fail("online_walking_s", "must be at least 2 s of walking");
    }
    section->optional("publish", config.publish_calibration);
    section->optional("follow_topic", config.follow_calibration_topic);
    section->optional("follow_from", config.calibration_source_service);
    if (config.calibration_source_service.empty()) {
      section->fail("follow_from", "must name the service whose gait/calibration is followed (e.g. estimator)");
    }
  }
  if (const auto section = root.optional_section("gaps")) {
    section->reject_unknown({"max_bridged_samples"});
    section->optional("max_bridged_samples", config.pipeline.max_bridged_gap_samples);
    if (config.pipeline.max_bridged_gap_samples > 40) {
      section->fail("max_bridged_samples", "must be <= 40 (200 ms); longer gaps cannot be interpolated honestly");
    }
  }
  if (const auto section = root.optional_section("input_limits")) {
    core::online::InputLimits& limits = config.pipeline.input_limits;
    section->reject_unknown({"acc_limit_mps2", "gyro_limit_radps"});
    section->optional("acc_limit_mps2", limits.acc_limit_mps2);
    section->optional("gyro_limit_radps", limits.gyro_limit_radps);
    validate_section(*section, limits);
  }
  if (const auto section = root.optional_section("standstill")) {
    core::online::StandstillConfig& standstill = config.pipeline.standstill;
    section->reject_unknown(
        {"gyro_threshold_radps", "min_quiet_s", "quiet_duration_s", "pause_factor", "pause_memory_s"});
    section->optional("gyro_threshold_radps", standstill.gyro_threshold_radps);
    section->optional("min_quiet_s", standstill.min_quiet_s);
    section->optional("quiet_duration_s", standstill.quiet_duration_s);
    section->optional("pause_factor", standstill.pause_factor);
    section->optional("pause_memory_s", standstill.pause_memory_s);
    validate_section(*section, standstill);
  }
  return config;
}

core::model::Model load_checked_model(const InferenceServiceConfig& config, core::model::ModelKind expected_kind) {
  core::model::Model model;
  try {
    model = core::model::load_model(config.model_path);
  } catch (const core::model::ModelFileError& e) {
    throw StartupError(e.what());
  }
  if (model.kind != expected_kind) {
    throw StartupError(config.model_path.string() + ": kind: the model is '" + core::model::to_string(model.kind) +
                       "', this service needs '" + core::model::to_string(expected_kind) + "'");
  }
  if (expected_kind == core::model::ModelKind::Estimator && config.mode_smoothing_ms != 0.0) {
    throw StartupError(
        "mode_smoothing_ms: only the classifier averages mode probabilities; the estimator's slope is averaged by "
        "slope_smoothing_ms (set 0 or leave it out)");
  }
  if (expected_kind == core::model::ModelKind::Classifier && config.slope_smoothing_ms != 0.0) {
    throw StartupError(
        "slope_smoothing_ms: only the estimator averages its slope; the classifier's probabilities are averaged by "
        "mode_smoothing_ms (set 0 or leave it out)");
  }
  const std::vector<std::string>& required = core::model::required_output_names(expected_kind);
  if (model.output_names != required) {
    const auto list = [](const std::vector<std::string>& names) {
      std::string text;
      for (const auto& n : names) {
        text += (text.empty() ? "" : ", ") + n;
      }
      return "[" + text + "]";
    };
    throw StartupError(config.model_path.string() + ": outputs: " + list(model.output_names) + ", this service reads " +
                       list(required) + " in this order");
  }
  try {
    core::model::check_feature_compatibility(model, config.pipeline.features, config.model_path.string());
  } catch (const std::invalid_argument& e) {
    throw StartupError(std::string(e.what()) + " (the configuration's features: section; docs/services.md)");
  }
  return model;
}

}  // namespace gaitdds::service

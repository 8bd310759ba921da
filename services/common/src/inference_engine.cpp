#include "gaitdds/service/inference_engine.hpp"

#include <spdlog/spdlog.h>

#include "gaitdds/core/io/yaml_config.hpp"

namespace gaitdds::service {

using core::online::DevicePipeline;
using core::online::Readiness;

namespace {
core::online::DeviceInput to_device_input(const InferenceInput& input) {
  return {input.seq, input.sample, input.flagged_invalid};
}
}  // namespace

InferenceEngine::InferenceEngine(Settings settings, core::model::Model model, CalibrationPolicy calibration)
    : settings_(std::move(settings)),
      model_(std::move(model)),
      predictor_(model_),
      window_(model_.features.network_input_size()),
      calibration_(std::move(calibration)) {}

void InferenceEngine::replace_model(core::model::Model model) {
  if (!(model.features == model_.features)) {
    throw std::invalid_argument("its features (window " + std::to_string(model.features.window_length_samples) +
                                " samples, filters, rate) differ from the running model's (window " +
                                std::to_string(model_.features.window_length_samples) +
                                " samples): a change of features needs a restart");
  }
  core::model::SingleSamplePredictor predictor(model);
  model_ = std::move(model);
  predictor_ = std::move(predictor);
}

InferenceEngine::ServedDevice* InferenceEngine::device_for(const std::string& id) {
  if (const auto found = devices_.find(id); found != devices_.end()) {
    return &found->second;
  }
  if (!settings_.devices.empty() && !settings_.devices.contains(id)) {
    return nullptr;
  }
  ServedDevice& served =
      devices_
          .emplace(id, ServedDevice{DevicePipeline(settings_.pipeline),
                                    core::online::OutputSmoother(settings_.output_smoothing_samples,
                                                                 model_.output_names.size(),
                                                                 core::online::first_averaged_output(model_.kind))})
          .first->second;
  DevicePipeline& device = served.pipeline;
  const DeviceStart start = calibration_.start_for(id);
  switch (start.kind) {
    case DeviceStart::Kind::FromFile:
      device.set_calibration(start.calibration->stats);
      served.announce_calibration = true;
      spdlog::info("{}: normalisation from {} ({} samples)", id, calibration_.file()->string(),
                   start.calibration->stats.samples_used);
      break;
    case DeviceStart::Kind::Remembered:
      device.set_calibration(start.calibration->stats);
      served.announce_calibration = true;
      spdlog::info("{}: normalisation from its calibration earlier in this run ({} samples)", id,
                   start.calibration->stats.samples_used);
      break;
    case DeviceStart::Kind::Online:
      device.start_online_calibration();
      spdlog::info("{}: calibrating online from the first {:.0f} s of level walking", id,
                   settings_.pipeline.online_calibration_walking_s);
      break;
    case DeviceStart::Kind::WaitForTopic:
      spdlog::info("{}: waiting for a calibration on gait/calibration", id);
      break;
  }
  return &served;
}

InferenceStep InferenceEngine::step(const InferenceInput& input) {
  InferenceStep step;
  ServedDevice* served = device_for(input.device_id);
  if (served == nullptr) {
    ++unknown_device_samples_;
    warnings_.warn(unknown_device_log_,
                   "samples from device '" + input.device_id + "', which is not in devices: ignored");
    return step;
  }
  step.known_device = true;
  served->last_sample_ns = input.monotonic_ns;
  DevicePipeline* device = &served->pipeline;
  step.device = device->step(to_device_input(input));
  step.wants_history = device->settling();
  report_input_problems(input, step.device);
  if (step.device.readiness == Readiness::Valid) {
    device->window().copy_flattened(window_);
    step.outputs = served->smoother.add(predictor_.predict(window_));
  } else {
    served->smoother.reset();
  }
  if (step.device.calibration_completed) {
    step.calibration_to_publish = core::io::DeviceCalibration{*device->calibration(), "online", input.wall_time_ns};
    record_online_result(input.device_id, *step.calibration_to_publish);
  } else if (served->announce_calibration) {
    step.calibration_to_publish = calibration_.start_for(input.device_id).calibration;
  }
  served->announce_calibration = false;
  return step;
}

std::size_t InferenceEngine::warm_start(const std::string& device_id, std::span<const InferenceInput> history) {
  const auto found = devices_.find(device_id);
  if (found == devices_.end() || !found->second.pipeline.settling()) {
    return 0;
  }
  DevicePipeline& device = found->second.pipeline;
  std::vector<core::online::DeviceInput> inputs;
  inputs.reserve(history.size());
  for (const InferenceInput& input : history) {
    inputs.push_back(to_device_input(input));
  }
  const std::size_t replayed = device.warm_start(inputs);
  // Right after a start the bridge's history is as short as the live stream:
  // those replays settle nothing and are retried, so only a settling one is told.
  if (replayed > 0 && !device.settling()) {
    ++warm_starts_;
    spdlog::info("{}: filters rebuilt from {} recent samples ({:.2f} s), settled", device_id, replayed,
                 static_cast<double>(replayed) / settings_.pipeline.features.sample_rate_hz);
  }
  return replayed;
}

void InferenceEngine::record_online_result(const std::string& id, const core::io::DeviceCalibration& calibration) {
  spdlog::info("{}: online calibration complete ({} samples)", id, calibration.stats.samples_used);
  try {
    calibration_.record_online_result(id, calibration);
  } catch (const core::io::ConfigError& e) {
    warnings_.warn_now(e.what());
  }
}

void InferenceEngine::report_input_problems(const InferenceInput& input, const core::online::DeviceStepResult& result) {
  if (result.missing_before > 0) {
    warnings_.warn(gap_log_, input.device_id + ": " + std::to_string(result.missing_before) +
                                 " samples missing before seq " + std::to_string(input.seq) +
                                 (result.gap_bridged ? " (bridged)" : " (window restarts)"));
  }
  if (result.swinging_backwards) {
    warnings_.warn(fault_log_, input.device_id +
                                   ": the shank swings backwards: the sensor is not mounted as the bridge's "
                                   "devices[].mounting says (estimates invalid)");
  } else if (result.readiness == Readiness::Fault) {
    warnings_.warn(fault_log_, input.device_id + ": sample seq " + std::to_string(input.seq) +
                                   " not used (invalid value, duplicate or out of order)");
  }
}

bool InferenceEngine::adopt_published_calibration(const std::string& device_id,
                                                  const core::io::DeviceCalibration& calibration) {
  if (!calibration_.follows_topic()) {
    return false;
  }
  ServedDevice* served = device_for(device_id);
  if (served == nullptr) {
    return false;
  }
  const auto current = served->pipeline.calibration();
  if (current && current->mean == calibration.stats.mean && current->std == calibration.stats.std) {
    return false;
  }
  served->pipeline.set_calibration(calibration.stats);
  calibration_.remember_adopted(device_id, calibration);
  spdlog::info("{}: normalisation from gait/calibration ({} samples)", device_id, calibration.stats.samples_used);
  return true;
}

void InferenceEngine::set_mode_label(const std::string& device_id, bool level_walking) {
  if (ServedDevice* served = device_for(device_id)) {
    served->pipeline.set_mode_is_level(level_walking);
  }
}

std::vector<std::string> InferenceEngine::release_idle_devices(std::int64_t now_ns) {
  std::vector<std::string> released;
  if (settings_.idle_release_ns <= 0) {
    return released;
  }
  for (auto it = devices_.begin(); it != devices_.end();) {
    const ServedDevice& served = it->second;
    if (served.last_sample_ns == 0 || now_ns - served.last_sample_ns < settings_.idle_release_ns) {
      ++it;
      continue;
    }
    const core::online::DeviceCounters& counters = served.pipeline.counters();
    released_counters_.invalid_samples += counters.invalid_samples;
    released_counters_.duplicates += counters.duplicates;
    released_counters_.gaps += counters.gaps;
    spdlog::info("{}: released after {:.0f} s without a sample{}", it->first,
                 static_cast<double>(now_ns - served.last_sample_ns) * 1e-9,
                 served.pipeline.calibration() ? " (its calibration is remembered)" : "");
    released.push_back(it->first);
    it = devices_.erase(it);
    ++released_devices_;
  }
  return released;
}

InferenceTotals InferenceEngine::totals() const {
  InferenceTotals totals{unknown_device_samples_ + released_counters_.invalid_samples + released_counters_.duplicates,
                         released_counters_.gaps, warm_starts_, released_devices_};
  for (const auto& [id, served] : devices_) {
    const core::online::DeviceCounters& counters = served.pipeline.counters();
    totals.rejected_samples += counters.invalid_samples + counters.duplicates;
    totals.sequence_gaps += counters.gaps;
  }
  return totals;
}

std::string InferenceEngine::device_summary() const {
  std::string text;
  for (const auto& [id, served] : devices_) {
    const DevicePipeline& device = served.pipeline;
    text += (text.empty() ? "" : ", ") + id;
    if (device.calibrating_online()) {
      text += " calibrating " + std::to_string(static_cast<int>(100.0 * device.online_calibration_progress())) + "%";
    }
  }
  if (warm_starts_ > 0) {
    text += "; " + std::to_string(warm_starts_) + " warm start" + (warm_starts_ == 1 ? "" : "s") +
            " from the bridge's history";
  }
  if (released_devices_ > 0) {
    text += "; " + std::to_string(released_devices_) + " released when idle";
  }
  return text;
}

}  // namespace gaitdds::service

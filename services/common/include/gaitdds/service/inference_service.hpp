#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "gaitdds/core/model/predictor.hpp"
#include "gaitdds/core/online/device_pipeline.hpp"
#include "gaitdds/service/calibration_sync.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/inference_config.hpp"
#include "gaitdds/service/latency_window.hpp"
#include "gaitdds/service/rate_limited_log.hpp"
#include "gaitdds/service/status_reporter.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/typed_reader.hpp"
#include "gaitdds/service/typed_writer.hpp"

namespace gaitdds::service {

[[nodiscard]] msg::EstimateStatus to_estimate_status(core::online::Readiness readiness);

// The fields every estimate carries about the sample it answers.
template <typename Estimate>
void stamp_source(Estimate& estimate, const msg::ImuSample& source, msg::EstimateStatus status) {
  estimate.device_id(source.device_id());
  estimate.source_seq(source.seq());
  estimate.source_mcu_time_us(source.mcu_time_us());
  estimate.source_host_time_ns(source.host_time_ns());
  estimate.status(status);
}

// The estimator and the classifier: per device, gait/imu → DevicePipeline →
// one network → one estimate per input sample. `Output` says which network
// and which message (PhaseOutput, ModeOutput). Everything runs on the
// gait/imu reader's listener thread, so an estimate is published in the same
// call that received its sample.
template <typename Output>
class InferenceService {
 public:
  using Estimate = typename Output::Message;

  InferenceService(InferenceServiceConfig config, core::model::Model model)
      : config_(std::move(config)),
        model_(std::move(model)),
        predictor_(model_),
        window_(model_.features.network_input_size()),
        calibration_file_(config_.calibration_file, model_.features),
        session_(participant_options()),
        estimate_writer_(session_, Output::kTopic, profiles::kEstimateWriter),
        calibration_writer_(session_, topics::kCalibration, profiles::kLatchedWriter),
        imu_reader_(session_, topics::kImu, profiles::kImuReader,
                    {.on_sample = [this](const msg::ImuSample& s, const fdds::SampleInfo&) { on_imu(s); },
                     .on_deadline_missed = [this](const fdds::InstanceHandle_t&) { ++input_deadline_misses_; },
                     .on_liveliness_changed = {}}),
        calibration_reader_(
            session_, topics::kCalibration, profiles::kLatchedReader,
            {.on_sample = [this](const msg::Calibration& c, const fdds::SampleInfo& info) { on_calibration(c, info); },
             .on_deadline_missed = {},
             .on_liveliness_changed = {}}),
        mode_label_reader_(session_, topics::kModeLabel, profiles::kLabelReader,
                           {.on_sample = [this](const msg::ModeLabel& l, const fdds::SampleInfo&) { on_label(l); },
                            .on_deadline_missed = {},
                            .on_liveliness_changed = {}}),
        status_(
            session_, Output::kServiceName, model_.model_id, [this] { return snapshot(); },
            config_.common.status_period) {
    publish_file_calibrations();
  }

  ~InferenceService() { status_.stop(); }

  InferenceService(const InferenceService&) = delete;
  InferenceService& operator=(const InferenceService&) = delete;

  StatusSnapshot snapshot() {
    StatusSnapshot s;
    const LatencySummary latency = latency_.take();
    s.samples_in = samples_in_;
    s.samples_out = estimate_writer_.counters().written;
    s.latency_median_us = latency.median_us;
    s.latency_max_us = latency.max_us;
    s.deadline_misses = input_deadline_misses_ + estimate_writer_.counters().deadline_misses;
    std::lock_guard lock(mutex_);
    std::uint64_t rejected = unknown_device_samples_;
    for (const auto& [id, device] : devices_) {
      const auto& c = device.counters();
      rejected += c.invalid_samples + c.duplicates;
      s.sequence_gaps += c.gaps;
    }
    s.samples_rejected = rejected;
    s.state = samples_in_ == 0                                 ? msg::SERVICE_STARTING
              : (latency.count == 0 || !last_warning_.empty()) ? msg::SERVICE_DEGRADED
                                                               : msg::SERVICE_RUNNING;
    s.message = last_warning_.empty() ? device_summary() : last_warning_;
    last_warning_.clear();
    return s;
  }

 private:
  DdsOptions participant_options() const {
    DdsOptions options = config_.common.dds;
    options.participant_name = std::string("gaitdds ") + Output::kServiceName + "@" + host_name();
    return options;
  }

  // What the file holds is the current calibration for everyone, unless we
  // were told to replace it (--recalibrate).
  void publish_file_calibrations() {
    if (!config_.publish_calibration || config_.recalibrate) {
      return;
    }
    for (const auto& [id, calibration] : calibration_file_.contents().devices) {
      calibration_writer_.write(to_message(id, calibration));
    }
  }

  core::online::DevicePipeline* device_for(const std::string& id) {
    auto found = devices_.find(id);
    if (found != devices_.end()) {
      return &found->second;
    }
    if (!config_.devices.empty() && !config_.devices.contains(id)) {
      return nullptr;
    }
    auto& device = devices_.emplace(id, core::online::DevicePipeline(config_.pipeline)).first->second;
    const auto& known = calibration_file_.contents().devices;
    if (const auto it = known.find(id); it != known.end() && !config_.recalibrate) {
      device.set_calibration(it->second.stats);
      spdlog::info("{}: normalisation from {} ({} samples)", id, config_.calibration_file->string(),
                   it->second.stats.samples_used);
    } else if (config_.online_calibration) {
      device.start_online_calibration();
      spdlog::info("{}: calibrating online from the first {:.0f} s of level walking", id,
                   config_.pipeline.online_calibration_walking_s);
    } else {
      spdlog::info("{}: waiting for a calibration on {}", id, topics::kCalibration);
    }
    return &device;
  }

  void on_imu(const msg::ImuSample& sample) {
    const std::int64_t received_ns = monotonic_ns();
    ++samples_in_;
    const std::string id = sample.device_id().to_string();
    std::lock_guard lock(mutex_);
    core::online::DevicePipeline* device = device_for(id);
    if (device == nullptr) {
      ++unknown_device_samples_;
      warn(unknown_device_log_, "samples from device '" + id + "', which is not in devices: ignored");
      return;
    }
    const core::online::DeviceStepResult result =
        device->step({sample.seq(),
                      {sample.acc_mps2()[1], sample.acc_mps2()[0], sample.gyro_radps()[2]},
                      (sample.flags() & msg::SAMPLE_FLAG_VALUE_INVALID) != 0});
    report_input_problems(id, sample.seq(), result);

    Estimate estimate;
    stamp_source(estimate, sample, to_estimate_status(result.readiness));
    std::span<const float> outputs;
    if (result.readiness == core::online::Readiness::Valid) {
      device->window().copy_flattened(window_);
      outputs = predictor_.predict(window_);
    }
    Output::fill(estimate, outputs);
    estimate.publish_host_time_ns(realtime_ns());
    estimate_writer_.write(estimate);
    latency_.add(static_cast<double>(monotonic_ns() - received_ns) / 1000.0);

    if (result.calibration_completed) {
      adopt_calibration(id, {*device->calibration(), "online", realtime_ns()});
    }
  }

  void report_input_problems(const std::string& id, std::uint32_t seq, const core::online::DeviceStepResult& result) {
    if (result.missing_before > 0) {
      warn(gap_log_, id + ": " + std::to_string(result.missing_before) + " samples missing before seq " +
                         std::to_string(seq) + (result.gap_bridged ? " (bridged)" : " (window restarts)"));
    }
    if (result.readiness == core::online::Readiness::Fault) {
      warn(fault_log_,
           id + ": sample seq " + std::to_string(seq) + " not used (invalid value, duplicate or out of order)");
    }
  }

  // Online result: remember, save and tell the others.
  void adopt_calibration(const std::string& id, const core::io::DeviceCalibration& calibration) {
    spdlog::info("{}: online calibration complete ({} samples)", id, calibration.stats.samples_used);
    if (const std::string error = calibration_file_.update(id, calibration); !error.empty()) {
      last_warning_ = error;
      spdlog::error("{}", error);
    }
    if (config_.publish_calibration) {
      calibration_writer_.write(to_message(id, calibration));
    }
  }

  void on_calibration(const msg::Calibration& message, const fdds::SampleInfo& info) {
    if (!config_.follow_calibration_topic ||
        info.sample_identity.writer_guid() == calibration_writer_.writer().guid()) {
      return;
    }
    const std::string id = message.device_id().to_string();
    const std::optional<core::io::DeviceCalibration> calibration = from_message(message);
    std::lock_guard lock(mutex_);
    if (!calibration) {
      warn(calibration_log_, id + ": ignored a gait/calibration message whose statistics are invalid");
      return;
    }
    core::online::DevicePipeline* device = device_for(id);
    if (device == nullptr) {
      return;
    }
    const auto current = device->calibration();
    if (current && current->mean == calibration->stats.mean && current->std == calibration->stats.std) {
      return;
    }
    device->set_calibration(calibration->stats);
    spdlog::info("{}: normalisation from {} ({} samples)", id, topics::kCalibration, calibration->stats.samples_used);
  }

  void on_label(const msg::ModeLabel& label) {
    std::lock_guard lock(mutex_);
    if (core::online::DevicePipeline* device = device_for(label.device_id().to_string())) {
      device->set_mode_is_level(label.mode() == msg::LEVEL_WALKING);
    }
  }

  void warn(RateLimitedLog& log, const std::string& text) {
    last_warning_ = text;
    std::uint64_t suppressed = 0;
    if (log.allow(suppressed)) {
      spdlog::warn("{}{}", text, suppressed > 0 ? " (+" + std::to_string(suppressed) + " similar)" : "");
    }
  }

  std::string device_summary() const {
    std::string text;
    for (const auto& [id, device] : devices_) {
      text += (text.empty() ? "" : ", ") + id;
      if (device.calibrating_online()) {
        text += " calibrating " + std::to_string(static_cast<int>(100.0 * device.online_calibration_progress())) + "%";
      }
    }
    return text;
  }

  InferenceServiceConfig config_;
  core::model::Model model_;
  core::model::SingleSamplePredictor predictor_;
  std::vector<float> window_;
  CalibrationFile calibration_file_;
  std::mutex mutex_;
  std::map<std::string, core::online::DevicePipeline> devices_;
  std::string last_warning_;
  std::uint64_t unknown_device_samples_ = 0;
  RateLimitedLog unknown_device_log_, gap_log_, fault_log_, calibration_log_;
  std::atomic<std::uint64_t> samples_in_{0};
  std::atomic<std::uint64_t> input_deadline_misses_{0};
  LatencyWindow latency_;

  DdsSession session_;
  TypedWriter<Estimate, typename Output::PubSubType> estimate_writer_;
  TypedWriter<msg::Calibration, msg::CalibrationPubSubType> calibration_writer_;
  TypedReader<msg::ImuSample, msg::ImuSamplePubSubType> imu_reader_;
  TypedReader<msg::Calibration, msg::CalibrationPubSubType> calibration_reader_;
  TypedReader<msg::ModeLabel, msg::ModeLabelPubSubType> mode_label_reader_;
  StatusReporter status_;
};

}  // namespace gaitdds::service

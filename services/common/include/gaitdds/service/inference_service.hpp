#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitdds/service/bundle_writer.hpp"
#include "gaitdds/service/calibration_sync.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/estimate_vetting.hpp"
#include "gaitdds/service/history_request_pacer.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/inference_config.hpp"
#include "gaitdds/service/inference_engine.hpp"
#include "gaitdds/service/latency_window.hpp"
#include "gaitdds/service/participant_directory.hpp"
#include "gaitdds/service/periodic_task.hpp"
#include "gaitdds/service/status_reporter.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/typed_reader.hpp"
#include "gaitdds/service/typed_writer.hpp"

namespace gaitdds::service {

// The sample's sagittal channels as the engine takes them (docs/topics.md).
[[nodiscard]] InferenceInput to_inference_input(const msg::ImuSample& sample);
// A gait/imu_history in the engine's terms, oldest first; std::nullopt if
// it holds a sample of another device than its own.
[[nodiscard]] std::optional<std::vector<InferenceInput>> to_inference_inputs(const msg::ImuHistory& history);
// "Send me your recent samples of this device", from `requester`.
[[nodiscard]] msg::ImuHistoryRequest history_request(const msg::ImuSample& newest, const char* requester);
// How often a settling device asks again when no usable history came.
inline constexpr std::int64_t kHistoryRequestRetryNs = 200'000'000;
// The engine the configuration asks for: its devices, pipeline and calibration.
[[nodiscard]] InferenceEngine make_inference_engine(const InferenceServiceConfig& config, core::model::Model model);
// gait/status of the estimator or the classifier; takes the latest warning.
[[nodiscard]] StatusSnapshot inference_status(InferenceEngine& engine, std::uint64_t samples_in,
                                              std::uint64_t estimates_written, std::uint64_t deadline_misses,
                                              LatencyWindow& latency, const EstimateVetting& vetting);
// Why a gait/calibration from a participant other than the source service was refused.
[[nodiscard]] std::string refused_calibration_warning(const std::string& device_id,
                                                      const std::optional<std::string>& sender,
                                                      const std::string& source_service, std::uint64_t refused);
// A rate-limited warning naming the checks an estimate failed.
void warn_implausible(InferenceEngine& engine, RateLimitedLog& log, const std::string& device_id, std::uint32_t seq,
                      std::uint16_t failed_checks);

// The fields every estimate carries about the sample it answers.
template <typename Estimate>
void stamp_source(Estimate& estimate, const msg::ImuSample& source) {
  estimate.device_id(source.device_id());
  estimate.source_seq(source.seq());
  estimate.source_mcu_time_us(source.mcu_time_us());
  estimate.source_host_time_ns(source.host_time_ns());
}

// Gives up the device's instance in `writer` (its topic is keyed by device_id).
template <typename Message, typename Writer>
void unregister_device(Writer& writer, const std::string& device_id) {
  Message key;
  key.device_id(device_id);
  writer.unregister(key);
}

// The estimator and the classifier as DDS services: gait/imu in, one
// estimate per sample out, calibrations in and out. The work itself is the
// InferenceEngine's (no DDS); this shell converts messages and publishes.
// `Output` says which message the network's outputs fill and how the filled
// message is checked (PhaseOutput, ModeOutput); the status is decided last,
// from the engine's readiness and those checks (EstimateVetting).
// Everything runs on the gait/imu reader's listener thread, so an estimate is
// published in the same call that received its sample. A sample that came in
// a gait/imu_batch is answered in a batch on the batch topic. Every answer
// written goes into the bundle topic too, for the recorder.
template <typename Output>
class InferenceService {
 public:
  using Estimate = typename Output::Message;

  InferenceService(const InferenceServiceConfig& config, core::model::Model model)
      : engine_(make_inference_engine(config, std::move(model))),
        vetting_(config.estimate_bounds),
        calibration_source_(config.calibration_source_service),
        session_(named_participant(config.common.dds, Output::kServiceName)),
        estimate_writer_(session_, Output::kTopic, profiles::kEstimateWriter),
        estimate_batch_writer_(session_, Output::kBatchTopic, profiles::kEstimateBatchWriter),
        estimate_bundle_writer_(session_, Output::kBundleTopic),
        calibration_writer_(
            engine_.calibration().publishes()
                ? std::make_unique<CalibrationWriter>(session_, topics::kCalibration, profiles::kLatchedWriter)
                : nullptr),
        history_request_writer_(session_, topics::kImuHistoryRequest, profiles::kHistoryRequestWriter),
        history_reader_(session_, topics::kImuHistory, profiles::kHistoryReader,
                        {.on_sample = [this](const msg::ImuHistory& h, const fdds::SampleInfo&) { on_history(h); },
                         .on_deadline_missed = {},
                         .on_writer_change = {}}),
        imu_reader_(session_, topics::kImu, profiles::kImuReader,
                    {.on_sample = [this](const msg::ImuSample& s, const fdds::SampleInfo&) { on_imu(s); },
                     .on_deadline_missed = [this](const fdds::InstanceHandle_t&) { ++input_deadline_misses_; },
                     .on_writer_change = {}}),
        imu_batch_reader_(
            session_, topics::kImuBatch, profiles::kImuBatchReader,
            {.on_sample = [this](const msg::ImuSampleBatch& b, const fdds::SampleInfo&) { on_imu_batch(b); },
             .on_deadline_missed = [this](const fdds::InstanceHandle_t&) { ++input_deadline_misses_; },
             .on_writer_change = {}}),
        calibration_reader_(
            session_, topics::kCalibration, profiles::kLatchedReader,
            {.on_sample = [this](const msg::Calibration& c, const fdds::SampleInfo& info) { on_calibration(c, info); },
             .on_deadline_missed = {},
             .on_writer_change = {}}),
        mode_label_reader_(session_, topics::kModeLabel, profiles::kLabelReader,
                           {.on_sample = [this](const msg::ModeLabel& l, const fdds::SampleInfo&) { on_label(l); },
                            .on_deadline_missed = {},
                            .on_writer_change = {}}),
        status_(
            session_, Output::kServiceName, engine_.model().model_id, [this] { return snapshot(); },
            config.common.status_period) {
    if (calibration_writer_) {
      for (const auto& [id, calibration] : engine_.calibration().to_publish_at_start()) {
        calibration_writer_->write(to_message(id, calibration));
      }
    }
  }

  ~InferenceService() {
    idle_release_.stop();
    status_.stop();
  }

  InferenceService(const InferenceService&) = delete;
  InferenceService& operator=(const InferenceService&) = delete;

  // The next sample is answered by `model` (see InferenceEngine::replace_model).
  void replace_model(core::model::Model model) {
    const std::string model_id = model.model_id;
    {
      std::lock_guard lock(mutex_);
      engine_.replace_model(std::move(model));
    }
    status_.set_model_id(model_id);
  }

  [[nodiscard]] std::string model_id() {
    std::lock_guard lock(mutex_);
    return engine_.model().model_id;
  }

  StatusSnapshot snapshot() {
    std::lock_guard lock(mutex_);
    StatusSnapshot status = inference_status(engine_, samples_in_, estimates_written_,
                                             input_deadline_misses_ + estimate_writer_.counters().deadline_misses +
                                                 estimate_batch_writer_.counters().deadline_misses,
                                             latency_, vetting_);
    status.samples_rejected += calibrations_refused_;
    return status;
  }

 private:
  // gait/imu: one answer on gait/phase or gait/mode.
  void on_imu(const msg::ImuSample& sample) {
    const std::int64_t received_ns = monotonic_ns();
    std::lock_guard lock(mutex_);
    Estimate estimate;
    const std::optional<FollowUp> follow_up = answer(sample, received_ns, estimate);
    if (!follow_up) {
      return;
    }
    if (estimate_writer_.write(estimate)) {
      ++estimates_written_;
      estimate_bundle_writer_.add(estimate);
    } else {
      warn_refused_write(sample.device_id().to_string(),
                         "the answer to sample " + std::to_string(sample.seq()) + " could not be written");
    }
    latency_.add(static_cast<double>(monotonic_ns() - received_ns) / 1000.0);
    act_on(*follow_up, sample, received_ns);
  }

  // gait/imu_batch: the answers to all its samples in one batch, written
  // once every sample of it has been answered.
  void on_imu_batch(const msg::ImuSampleBatch& batch) {
    const std::int64_t received_ns = monotonic_ns();
    std::lock_guard lock(mutex_);
    typename Output::BatchMessage answers;
    answers.estimates().reserve(batch.samples().size());
    std::vector<std::pair<const msg::ImuSample*, FollowUp>> follow_ups;
    follow_ups.reserve(batch.samples().size());
    for (const msg::ImuSample& sample : batch.samples()) {
      Estimate estimate;
      if (std::optional<FollowUp> follow_up = answer(sample, received_ns, estimate)) {
        answers.estimates().push_back(std::move(estimate));
        follow_ups.emplace_back(&sample, std::move(*follow_up));
      }
    }
    if (follow_ups.empty()) {
      return;
    }
    if (estimate_batch_writer_.write(answers)) {
      estimates_written_ += answers.estimates().size();
      for (const Estimate& estimate : answers.estimates()) {
        estimate_bundle_writer_.add(estimate);
      }
    } else {
      warn_refused_write(follow_ups.front().first->device_id().to_string(),
                         "a batch of " + std::to_string(follow_ups.size()) + " answers could not be written");
    }
    const double latency_us = static_cast<double>(monotonic_ns() - received_ns) / 1000.0;
    for (const auto& [sample, follow_up] : follow_ups) {
      latency_.add(latency_us);
      act_on(follow_up, *sample, received_ns);
    }
  }

  // What an answered sample asks of the other topics, once its answer is out.
  struct FollowUp {
    std::optional<core::io::DeviceCalibration> calibration_to_publish;
    bool wants_history = false;
  };

  // Under mutex_: for a device the engine serves, `estimate` filled, judged
  // and stamped from the engine's step for `sample`; std::nullopt otherwise.
  std::optional<FollowUp> answer(const msg::ImuSample& sample, std::int64_t received_ns, Estimate& estimate) {
    ++samples_in_;
    InferenceInput input = to_inference_input(sample);
    input.wall_time_ns = realtime_ns();
    input.monotonic_ns = received_ns;
    const InferenceStep step = engine_.step(input);
    if (!step.known_device) {
      return std::nullopt;
    }
    stamp_source(estimate, sample);
    const EstimateVerdict verdict = fill_and_judge<Output>(estimate, step, vetting_);
    if (verdict.failed_checks != 0) {
      warn_implausible(engine_, implausible_log_, input.device_id, sample.seq(), verdict.failed_checks);
    }
    estimate.publish_host_time_ns(realtime_ns());
    return FollowUp{step.calibration_to_publish, step.wants_history};
  }

  // Under mutex_: publishes the calibration and asks for the history `follow_up` wants.
  void act_on(const FollowUp& follow_up, const msg::ImuSample& sample, std::int64_t received_ns) {
    const std::string device_id = sample.device_id().to_string();
    if (follow_up.calibration_to_publish && calibration_writer_) {
      calibration_writer_->write(to_message(device_id, *follow_up.calibration_to_publish));
    }
    if (follow_up.wants_history && history_requests_.due(device_id, received_ns)) {
      history_request_writer_.write(history_request(sample, Output::kServiceName));
    }
  }

  void warn_refused_write(const std::string& device_id, const std::string& what) {
    const std::uint64_t refused =
        estimate_writer_.counters().write_failures + estimate_batch_writer_.counters().write_failures;
    engine_.warnings().warn(write_log_,
                            device_id + ": " + what + " (Fast DDS refused it; " + std::to_string(refused) + " so far)");
  }

  // Devices silent for idle_release_s: their state goes, and so do their
  // instances in our writers, so neither grows with every device ever seen.
  void release_idle_devices() {
    std::lock_guard lock(mutex_);
    for (const std::string& device_id : engine_.release_idle_devices(monotonic_ns())) {
      history_requests_.forget(device_id);
      unregister_device<msg::ImuHistoryRequest>(history_request_writer_, device_id);
      unregister_device<Estimate>(estimate_writer_, device_id);
      if (calibration_writer_) {
        unregister_device<msg::Calibration>(*calibration_writer_, device_id);
      }
    }
  }

  void on_history(const msg::ImuHistory& history) {
    const std::optional<std::vector<InferenceInput>> inputs = to_inference_inputs(history);
    std::lock_guard lock(mutex_);
    if (!inputs) {
      engine_.warnings().warn(history_log_, history.device_id().to_string() +
                                                ": ignored a gait/imu_history holding other devices' samples");
      return;
    }
    engine_.warm_start(history.device_id().to_string(), *inputs);
  }

  void on_calibration(const msg::Calibration& message, const fdds::SampleInfo& info) {
    if (!engine_.calibration().follows_topic() ||
        (calibration_writer_ && info.sample_identity.writer_guid() == calibration_writer_->writer().guid())) {
      return;  // not followed, or our own
    }
    const std::optional<core::io::DeviceCalibration> calibration = from_message(message);
    const std::optional<std::string> sender = session_.participant_name_of(info.sample_identity.writer_guid());
    std::lock_guard lock(mutex_);
    if (!sender || !is_participant_of_service(*sender, calibration_source_)) {
      ++calibrations_refused_;
      engine_.warnings().warn(calibration_log_,
                              refused_calibration_warning(message.device_id().to_string(), sender, calibration_source_,
                                                          calibrations_refused_));
      return;
    }
    if (!calibration) {
      engine_.warnings().warn(
          calibration_log_,
          message.device_id().to_string() + ": ignored a gait/calibration message whose statistics are invalid");
      return;
    }
    engine_.adopt_published_calibration(message.device_id().to_string(), *calibration);
  }

  void on_label(const msg::ModeLabel& label) {
    std::lock_guard lock(mutex_);
    engine_.set_mode_label(label.device_id().to_string(), label.mode() == msg::LEVEL_WALKING);
  }

  std::mutex mutex_;  // engine_, vetting_
  InferenceEngine engine_;
  EstimateVetting vetting_;
  RateLimitedLog calibration_log_;
  RateLimitedLog implausible_log_;
  RateLimitedLog history_log_;
  RateLimitedLog write_log_;
  std::atomic<std::uint64_t> samples_in_{0};
  std::atomic<std::uint64_t> input_deadline_misses_{0};
  std::uint64_t estimates_written_ = 0;  // one by one and in batches
  LatencyWindow latency_;
  std::string calibration_source_;          // the service whose gait/calibration is followed
  std::uint64_t calibrations_refused_ = 0;  // from anyone else
  HistoryRequestPacer history_requests_{kHistoryRequestRetryNs};

  DdsSession session_;
  TypedWriter<Estimate, typename Output::PubSubType> estimate_writer_;
  TypedWriter<typename Output::BatchMessage, typename Output::BatchPubSubType> estimate_batch_writer_;
  BundleWriter<typename Output::BatchMessage, typename Output::BatchPubSubType> estimate_bundle_writer_;
  // Only a service that publishes calibrations has a writer: the classifier's
  // DDS Security permissions do not allow one.
  using CalibrationWriter = TypedWriter<msg::Calibration, msg::CalibrationPubSubType>;
  std::unique_ptr<CalibrationWriter> calibration_writer_;
  // Before imu_reader_: its listener may write a request while the constructor still runs.
  TypedWriter<msg::ImuHistoryRequest, msg::ImuHistoryRequestPubSubType> history_request_writer_;
  TypedReader<msg::ImuHistory, msg::ImuHistoryPubSubType> history_reader_;
  TypedReader<msg::ImuSample, msg::ImuSamplePubSubType> imu_reader_;
  TypedReader<msg::ImuSampleBatch, msg::ImuSampleBatchPubSubType> imu_batch_reader_;
  TypedReader<msg::Calibration, msg::CalibrationPubSubType> calibration_reader_;
  TypedReader<msg::ModeLabel, msg::ModeLabelPubSubType> mode_label_reader_;
  StatusReporter status_;
  PeriodicTask idle_release_{std::chrono::seconds(1), [this] { release_idle_devices(); }};
};

}  // namespace gaitdds::service

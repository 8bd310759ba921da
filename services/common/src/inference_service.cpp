#include "gaitdds/service/inference_service.hpp"

#include <spdlog/spdlog.h>

namespace gaitdds::service {

InferenceInput to_inference_input(const msg::ImuSample& sample) {
  return {sample.device_id().to_string(), sample.seq(),
          core::signal::SagittalSample::from_shank_frame(sample.acc_mps2(), sample.gyro_radps()),
          (sample.flags() & msg::SAMPLE_FLAG_VALUE_INVALID) != 0, 0};
}

std::optional<std::vector<InferenceInput>> to_inference_inputs(const msg::ImuHistory& history) {
  std::vector<InferenceInput> inputs;
  inputs.reserve(history.samples().size());
  for (const msg::ImuSample& sample : history.samples()) {
    if (sample.device_id() != history.device_id()) {
      return std::nullopt;
    }
    inputs.push_back(to_inference_input(sample));
  }
  return inputs;
}

msg::ImuHistoryRequest history_request(const msg::ImuSample& newest, const char* requester) {
  msg::ImuHistoryRequest request;
  request.device_id(newest.device_id());
  request.requester(requester);
  request.newest_seq(newest.seq());
  return request;
}

InferenceEngine make_inference_engine(const InferenceServiceConfig& config, core::model::Model model) {
  CalibrationPolicy calibration({config.calibration_file, config.online_calibration, config.publish_calibration,
                                 config.follow_calibration_topic, config.recalibrate},
                                model.features);
  if (!calibration.refused_file().empty()) {
    spdlog::error("calibration file refused: {}", calibration.refused_file());
  }
  return {{config.devices, config.pipeline, static_cast<std::int64_t>(config.idle_release_s * 1e9),
           core::online::smoothing_window_samples(
               model.kind == core::model::ModelKind::Classifier ? config.mode_smoothing_ms : config.slope_smoothing_ms,
               model.features.sample_rate_hz)},
          std::move(model),
          std::move(calibration)};
}

StatusSnapshot inference_status(InferenceEngine& engine, std::uint64_t samples_in, std::uint64_t estimates_written,
                                std::uint64_t deadline_misses, LatencyWindow& latency, const EstimateVetting& vetting) {
  StatusSnapshot s;
  const LatencySummary summary = latency.take();
  const InferenceTotals totals = engine.totals();
  s.samples_in = samples_in;
  s.samples_out = estimates_written;
  s.samples_rejected = totals.rejected_samples;
  s.sequence_gaps = totals.sequence_gaps;
  s.deadline_misses = deadline_misses;
  s.latency_median_us = summary.median_us;
  s.latency_max_us = summary.max_us;
  const std::string& refused_calibration = engine.calibration().refused_file();
  s.state = samples_in == 0                                                                   ? msg::SERVICE_STARTING
            : (summary.count == 0 || engine.warnings().any() || !refused_calibration.empty()) ? msg::SERVICE_DEGRADED
                                                                                              : msg::SERVICE_RUNNING;
  s.refused_by_reason = vetting.refused_by_reason();
  const std::string warning = engine.warnings().take();
  s.message = !warning.empty()               ? warning
              : !refused_calibration.empty() ? "calibration file refused: " + refused_calibration
                                             : engine.device_summary();
  return s;
}

std::string refused_calibration_warning(const std::string& device_id, const std::optional<std::string>& sender,
                                        const std::string& source_service, std::uint64_t refused) {
  return device_id + ": refused a gait/calibration from " + (sender ? "'" + *sender + "'" : "an unknown participant") +
         ", not the calibration source 'gaitdds " + source_service + "@…' (calibration.follow_from; " +
         std::to_string(refused) + " refused so far)";
}

void warn_implausible(InferenceEngine& engine, RateLimitedLog& log, const std::string& device_id, std::uint32_t seq,
                      std::uint16_t failed_checks) {
  engine.warnings().warn(log, device_id + ": estimate for sample " + std::to_string(seq) + " failed its checks (" +
                                  core::online::describe_failed_checks(failed_checks) +
                                  "): sent as ESTIMATE_IMPLAUSIBLE");
}

}  // namespace gaitdds::service

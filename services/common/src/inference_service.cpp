#include "gaitdds/service/inference_service.hpp"

namespace gaitdds::service {

msg::EstimateStatus to_estimate_status(core::online::Readiness readiness) {
  switch (readiness) {
    case core::online::Readiness::Valid:
      return msg::ESTIMATE_VALID;
    case core::online::Readiness::Calibrating:
      return msg::ESTIMATE_CALIBRATING;
    case core::online::Readiness::NotWalking:
      return msg::ESTIMATE_NOT_WALKING;
    case core::online::Readiness::InputGap:
      return msg::ESTIMATE_INPUT_GAP;
    case core::online::Readiness::Fault:
      return msg::ESTIMATE_FAULT;
  }
  return msg::ESTIMATE_FAULT;
}

InferenceInput to_inference_input(const msg::ImuSample& sample) {
  return {sample.device_id().to_string(), sample.seq(),
          core::signal::SagittalSample::from_shank_frame(sample.acc_mps2(), sample.gyro_radps()),
          (sample.flags() & msg::SAMPLE_FLAG_VALUE_INVALID) != 0, 0};
}

InferenceEngine make_inference_engine(const InferenceServiceConfig& config, core::model::Model model) {
  CalibrationPolicy calibration({config.calibration_file, config.online_calibration, config.publish_calibration,
                                 config.follow_calibration_topic, config.recalibrate},
                                model.features);
  return {{config.devices, config.pipeline}, std::move(model), std::move(calibration)};
}

StatusSnapshot inference_status(InferenceEngine& engine, std::uint64_t samples_in, const WriterCounters& estimates,
                                std::uint64_t input_deadline_misses, LatencyWindow& latency) {
  StatusSnapshot s;
  const LatencySummary summary = latency.take();
  const InferenceTotals totals = engine.totals();
  s.samples_in = samples_in;
  s.samples_out = estimates.written;
  s.samples_rejected = totals.rejected_samples;
  s.sequence_gaps = totals.sequence_gaps;
  s.deadline_misses = input_deadline_misses + estimates.deadline_misses;
  s.latency_median_us = summary.median_us;
  s.latency_max_us = summary.max_us;
  s.state = samples_in == 0                                   ? msg::SERVICE_STARTING
            : (summary.count == 0 || engine.warnings().any()) ? msg::SERVICE_DEGRADED
                                                              : msg::SERVICE_RUNNING;
  const std::string warning = engine.warnings().take();
  s.message = warning.empty() ? engine.device_summary() : warning;
  return s;
}

}  // namespace gaitdds::service

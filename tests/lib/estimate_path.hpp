#pragma once

// The estimate path of the three services without DDS, for the property
// test and the fuzz target: one uplink sample as the bridge passes it on →
// estimator and classifier (InferenceEngine, the services' own outputs and
// vetting) → their messages → the downlink gate → the frame for the MCU.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "gaitdds/classifier/mode_output.hpp"
#include "gaitdds/core/io/calibration_file.hpp"
#include "gaitdds/core/model/model.hpp"
#include "gaitdds/estimator/phase_output.hpp"
#include "gaitdds/sensor_bridge/downlink_gate.hpp"
#include "gaitdds/sensor_bridge/estimate_parts.hpp"
#include "gaitdds/service/estimate_vetting.hpp"
#include "gaitdds/service/inference_engine.hpp"

namespace gaitdds::test {

class EstimatePath {
 public:
  static constexpr const char* kDevice = "d";

  EstimatePath(const core::model::Model& estimator, const core::model::Model& classifier,
               const core::io::DeviceCalibration& calibration, const core::online::EstimateBounds& bounds)
      : estimator_({{}, {}}, estimator, online_policy(estimator)),
        classifier_({{}, {}}, classifier, online_policy(classifier)),
        phase_vetting_(bounds),
        mode_vetting_(bounds),
        gate_(0, {}, bounds, 0) {
    (void)estimator_.adopt_published_calibration(kDevice, calibration);
    (void)classifier_.adopt_published_calibration(kDevice, calibration);
  }

  // The frame for sample `seq`, received at `now_ns` in `condition`; both
  // answers reach the bridge within the next 0.2 ms.
  std::optional<mcu_link::EstimateMessage> answer(std::uint32_t seq, const core::signal::SagittalSample& sample,
                                                  const sensor_bridge::SampleCondition& condition,
                                                  std::int64_t now_ns) {
    gate_.sample_received(seq, now_ns, condition);
    const service::InferenceInput input{kDevice, seq, sample, condition.input_fault, 0};
    msg::GaitPhaseEstimate phase;
    msg::ModeEstimate mode;
    (void)service::fill_and_judge<estimator::PhaseOutput>(phase, estimator_.step(input), phase_vetting_);
    (void)service::fill_and_judge<classifier::ModeOutput>(mode, classifier_.step(input), mode_vetting_);
    phase.source_seq(seq);
    mode.source_seq(seq);
    (void)gate_.on_phase(sensor_bridge::phase_part(phase), now_ns + 100'000);
    return gate_.on_mode(sensor_bridge::mode_part(mode), now_ns + 200'000);
  }
  // The MCU counts afresh (the uplink checker saw a restart).
  void restart_sequence() { gate_.restart_sequence(); }

 private:
  static service::CalibrationPolicy online_policy(const core::model::Model& m) {
    return service::CalibrationPolicy({std::nullopt, false, true, true, false}, m.features);
  }

  service::InferenceEngine estimator_, classifier_;
  service::EstimateVetting phase_vetting_, mode_vetting_;
  sensor_bridge::DownlinkGate gate_;
};

// Why a frame must not reach a prosthesis, checked without the gate's own
// code; std::nullopt when it may. A valid frame carries only finite,
// in-range values whose mode and slope agree; an invalid one names a reason.
inline std::optional<std::string> unsafe_because(const mcu_link::EstimateMessage& frame,
                                                 const core::online::EstimateBounds& bounds) {
  if (frame.valid == 0) {
    return frame.invalid_reasons == 0 ? std::optional<std::string>("an invalid frame without a reason") : std::nullopt;
  }
  if (frame.invalid_reasons != 0) {
    return "a valid frame with invalid reasons " + std::to_string(frame.invalid_reasons);
  }
  if (!(std::isfinite(frame.phase_percent) && frame.phase_percent >= 0.0F && frame.phase_percent < 100.0F)) {
    return "valid with phase " + std::to_string(frame.phase_percent);
  }
  if (!(std::isfinite(frame.slope_deg) && std::abs(frame.slope_deg) <= bounds.slope_limit_deg)) {
    return "valid with slope " + std::to_string(frame.slope_deg);
  }
  if (frame.mode > 2) {
    return "valid with mode " + std::to_string(frame.mode);
  }
  float sum = 0.0F;
  for (const float p : frame.mode_probabilities) {
    if (!(std::isfinite(p) && p >= 0.0F && p <= 1.0F)) {
      return "valid with probability " + std::to_string(p);
    }
    sum += p;
  }
  if (std::abs(sum - 1.0F) > 2e-3F) {
    return "valid with probabilities summing to " + std::to_string(sum);
  }
  if (core::online::mode_slope_disagreement(frame.mode, frame.slope_deg, bounds) !=
      core::online::ModeSlopeDisagreement::kNone) {
    return "valid with mode " + std::to_string(frame.mode) + " and slope " + std::to_string(frame.slope_deg);
  }
  return std::nullopt;
}

}  // namespace gaitdds::test

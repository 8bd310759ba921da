#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <array>
#include <cstdint>

#include "gaitdds/core/online/device_pipeline.hpp"
#include "gaitdds/core/online/estimate_checks.hpp"
#include "gaitdds/service/inference_engine.hpp"

namespace gaitdds::service {

// What status an estimate leaves a service with: the single definition of
// a safe estimate on the way out (docs/safety.md). No DDS participant.
struct EstimateVerdict {
  msg::EstimateStatus status = msg::ESTIMATE_UNKNOWN;
  std::uint16_t failed_checks = 0;  // estimate_check bits; non-zero only with ESTIMATE_IMPLAUSIBLE
};

class EstimateVetting {
 public:
  explicit EstimateVetting(const core::online::EstimateBounds& bounds) : bounds_(bounds) {}

  // `failed_checks` is what the output's check found in the filled message;
  // it only matters when the engine says the estimate is ready. Counts
  // every failed check.
  EstimateVerdict judge(core::online::Readiness readiness, std::uint16_t failed_checks);

  [[nodiscard]] const core::online::EstimateBounds& bounds() const { return bounds_; }
  // Index i counts estimates that failed check bit 1 << i.
  [[nodiscard]] const std::array<std::uint64_t, 16>& refused_by_reason() const { return refused_by_reason_.counts(); }

 private:
  core::online::EstimateBounds bounds_;
  core::online::ReasonCounts refused_by_reason_;
};

[[nodiscard]] msg::EstimateStatus to_estimate_status(core::online::Readiness readiness);

// The one way out of a service: fills the estimate from the engine's step
// with `Output` (PhaseOutput, ModeOutput), checks the filled message, and
// only then sets its status. A refused estimate carries NaN, like every
// other estimate that is not valid.
template <typename Output>
EstimateVerdict fill_and_judge(typename Output::Message& estimate, const InferenceStep& step,
                               EstimateVetting& vetting) {
  Output::fill(estimate, step.outputs);
  const EstimateVerdict verdict = vetting.judge(step.device.readiness, Output::check(estimate, vetting.bounds()));
  estimate.status(verdict.status);
  estimate.failed_checks(verdict.failed_checks);
  if (verdict.failed_checks != 0) {
    Output::fill(estimate, {});
  }
  return verdict;
}

}  // namespace gaitdds::service

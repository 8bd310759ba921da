#include "gaitdds/service/estimate_vetting.hpp"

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

EstimateVerdict EstimateVetting::judge(core::online::Readiness readiness, std::uint16_t failed_checks) {
  if (readiness != core::online::Readiness::Valid) {
    return {to_estimate_status(readiness), 0};
  }
  failed_checks &= core::online::estimate_check::kAll;
  if (failed_checks == 0) {
    return {msg::ESTIMATE_VALID, 0};
  }
  refused_by_reason_.add(failed_checks);
  return {msg::ESTIMATE_IMPLAUSIBLE, failed_checks};
}

}  // namespace gaitdds::service

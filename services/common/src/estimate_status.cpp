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

}  // namespace gaitdds::service

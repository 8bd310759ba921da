#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <span>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/online/estimate_checks.hpp"
#include "gaitdds/service/topic_names.hpp"

namespace gaitdds::estimator {

// The estimator's network outputs (phase_x, phase_y, slope_deg) as a
// gait/phase message. Without outputs (status not valid) every number is
// NaN, so a consumer that forgets to check the status cannot use it.
struct PhaseOutput {
  using Message = msg::GaitPhaseEstimate;
  using PubSubType = msg::GaitPhaseEstimatePubSubType;
  using BatchMessage = msg::GaitPhaseEstimateBatch;
  using BatchPubSubType = msg::GaitPhaseEstimateBatchPubSubType;
  static constexpr const char* kServiceName = "estimator";
  static constexpr const char* kTopic = service::topics::kPhase;
  static constexpr const char* kBatchTopic = service::topics::kPhaseBatch;
  static constexpr const char* kBundleTopic = service::topics::kPhaseBundle;
  static constexpr core::model::ModelKind kModelKind = core::model::ModelKind::Estimator;

  static void fill(Message& message, std::span<const float> outputs);
  // The estimate_check bits the filled message fails.
  [[nodiscard]] static std::uint16_t check(const Message& message, const core::online::EstimateBounds& bounds);
};

}  // namespace gaitdds::estimator

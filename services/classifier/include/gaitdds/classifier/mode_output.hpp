#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <span>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/online/estimate_checks.hpp"
#include "gaitdds/service/topic_names.hpp"

namespace gaitdds::classifier {

// The classifier's network outputs (probabilities of LW, SA, SD) as a
// gait/mode message: mode = argmax. Without outputs the probabilities are
// NaN (the mode field then says nothing) and the status says not valid.
struct ModeOutput {
  using Message = msg::ModeEstimate;
  using PubSubType = msg::ModeEstimatePubSubType;
  using BatchMessage = msg::ModeEstimateBatch;
  using BatchPubSubType = msg::ModeEstimateBatchPubSubType;
  static constexpr const char* kServiceName = "classifier";
  static constexpr const char* kTopic = service::topics::kMode;
  static constexpr const char* kBatchTopic = service::topics::kModeBatch;
  static constexpr const char* kBundleTopic = service::topics::kModeBundle;
  static constexpr core::model::ModelKind kModelKind = core::model::ModelKind::Classifier;

  static void fill(Message& message, std::span<const float> outputs);
  // The estimate_check bits the filled message fails.
  [[nodiscard]] static std::uint16_t check(const Message& message, const core::online::EstimateBounds& bounds);
};

}  // namespace gaitdds::classifier

#pragma once

#include <gaitdds/msg/gaitdds.h>

#include <cstdint>

namespace gaitdds::service {

// The samples inside each batch type, so that code over batches is written once.
inline auto& batch_elements(msg::ImuSampleBatch& batch) { return batch.samples(); }
inline const auto& batch_elements(const msg::ImuSampleBatch& batch) { return batch.samples(); }
inline auto& batch_elements(msg::ContactSampleBatch& batch) { return batch.samples(); }
inline const auto& batch_elements(const msg::ContactSampleBatch& batch) { return batch.samples(); }
inline auto& batch_elements(msg::GaitPhaseEstimateBatch& batch) { return batch.estimates(); }
inline const auto& batch_elements(const msg::GaitPhaseEstimateBatch& batch) { return batch.estimates(); }
inline auto& batch_elements(msg::ModeEstimateBatch& batch) { return batch.estimates(); }
inline const auto& batch_elements(const msg::ModeEstimateBatch& batch) { return batch.estimates(); }

// When its writer's host stamped a sample on the way out: a gait/imu or
// gait/contact sample when the bridge received it, an estimate when it was
// published.
inline std::int64_t outgoing_host_time_ns(const msg::ImuSample& sample) { return sample.host_time_ns(); }
inline std::int64_t outgoing_host_time_ns(const msg::ContactSample& sample) { return sample.host_time_ns(); }
inline std::int64_t outgoing_host_time_ns(const msg::GaitPhaseEstimate& estimate) {
  return estimate.publish_host_time_ns();
}
inline std::int64_t outgoing_host_time_ns(const msg::ModeEstimate& estimate) { return estimate.publish_host_time_ns(); }

}  // namespace gaitdds::service

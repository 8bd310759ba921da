// Uses one core algorithm and one topic type from an installed gaitdds and
// exits non-zero if either does not behave.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gaitdds/msg/gaitddsPubSubTypes.h>
#include <gaitdds/core/signal/gait_phase.hpp>
#include <gaitdds/core/signal/preprocessor.hpp>

#include <cmath>
#include <cstdio>

int main() {
  gaitdds::core::signal::Preprocessor preprocessor{gaitdds::core::signal::FeatureConfig{}};
  if (preprocessor.step({9.81, 0.0, 0.0}) != gaitdds::core::signal::PreprocessStatus::Uncalibrated) {
    std::puts("package_consumer: unexpected preprocessor status");
    return 1;
  }
  if (std::abs(gaitdds::core::signal::circular_phase_error(99.0, 1.0) - 2.0) > 1e-12) {
    std::puts("package_consumer: wrong circular phase error");
    return 1;
  }

  gaitdds::msg::GaitPhaseEstimate estimate;
  estimate.device_id("left_shank");
  estimate.phase_percent(63.0);
  gaitdds::msg::GaitPhaseEstimatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  gaitdds::msg::GaitPhaseEstimate decoded;
  if (!type.serialize(&estimate, &payload) || !type.deserialize(&payload, &decoded) || !(decoded == estimate)) {
    std::puts("package_consumer: GaitPhaseEstimate did not round-trip");
    return 1;
  }
  std::puts("package_consumer: OK");
  return 0;
}

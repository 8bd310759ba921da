#include <utility>

#include "gaitdds/mcu_link/messages.hpp"

namespace gaitdds::mcu_link {

std::string describe_invalid_reasons(std::uint16_t reasons) {
  static constexpr std::pair<std::uint16_t, const char*> kNames[] = {
      {kInvalidNoEstimateYet, "no estimate yet"},
      {kInvalidEstimateLate, "late"},
      {kInvalidEstimateTooOld, "too old"},
      {kInvalidPublisherUntrusted, "publisher lost or duplicated"},
      {kInvalidStatusNotValid, "status not valid"},
      {kInvalidInputFault, "input fault"},
      {kInvalidSuperseded, "superseded"},
      {kInvalidNotFinite, "not finite"},
      {kInvalidPhaseOutOfRange, "phase out of range"},
      {kInvalidSlopeOutOfRange, "slope out of range"},
      {kInvalidModeOutOfRange, "mode out of range"},
      {kInvalidLowConfidence, "low confidence"},
      {kInvalidSampleRate, "sample rate"},
      {kInvalidSaturated, "saturated"},
      {kInvalidModeSlopeDisagree, "mode and slope disagree"},
      {kInvalidWatchdog, "watchdog"}};
  std::string text;
  for (const auto& [bit, name] : kNames) {
    if ((reasons & bit) != 0) {
      text += (text.empty() ? "" : ", ") + std::string(name);
    }
  }
  return text;
}

}  // namespace gaitdds::mcu_link

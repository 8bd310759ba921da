#include "gaitdds/service/history_request_pacer.hpp"

namespace gaitdds::service {

bool HistoryRequestPacer::due(const std::string& device_id, std::int64_t now_ns) {
  const auto [entry, first] = last_request_ns_.try_emplace(device_id, now_ns);
  if (!first && now_ns - entry->second < retry_period_ns_) {
    return false;
  }
  entry->second = now_ns;
  ++requests_;
  return true;
}

}  // namespace gaitdds::service

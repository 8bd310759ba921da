#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace gaitdds::service {

// When a settling device asks the sensor bridge for its recent samples
// (gait/imu_history_request): at once, then again every `retry_period_ns`
// while it is still settling — the request or the answer may be lost, or
// the bridge not matched yet after a restart or a cut link.
class HistoryRequestPacer {
 public:
  explicit HistoryRequestPacer(std::int64_t retry_period_ns) : retry_period_ns_(retry_period_ns) {}

  // Whether to send a request for the device now (monotonic ns); if so, it counts as sent.
  bool due(const std::string& device_id, std::int64_t now_ns);
  void forget(const std::string& device_id) { last_request_ns_.erase(device_id); }
  [[nodiscard]] std::uint64_t requests() const { return requests_; }

 private:
  std::int64_t retry_period_ns_;
  std::map<std::string, std::int64_t> last_request_ns_;
  std::uint64_t requests_ = 0;
};

}  // namespace gaitdds::service

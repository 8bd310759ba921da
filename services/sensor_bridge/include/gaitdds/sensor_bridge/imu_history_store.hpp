#pragma once

#include <gaitdds/msg/gaitdds.h>

#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace gaitdds::sensor_bridge {

// The bridge's last gait/imu samples per device, as published: what a
// settling estimator or classifier asks for on gait/imu_history_request
// (docs/reliability.md). Each device's ring is allocated at construction,
// so keeping a sample never allocates. Thread-safe: kept from the link
// thread, read from the request listener.
class ImuHistoryStore {
 public:
  ImuHistoryStore(const std::vector<std::string>& device_ids, std::size_t samples_per_device);

  void keep(const msg::ImuSample& sample);
  // The device's kept samples, oldest first; no samples for a device not kept.
  [[nodiscard]] msg::ImuHistory history_of(const std::string& device_id) const;

 private:
  struct Ring {
    std::vector<msg::ImuSample> samples;  // capacity_ slots
    std::size_t next = 0;
    std::size_t count = 0;
  };
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::map<std::string, Ring, std::less<>> rings_;
};

}  // namespace gaitdds::sensor_bridge

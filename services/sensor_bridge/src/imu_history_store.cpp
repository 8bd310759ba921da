#include "gaitdds/sensor_bridge/imu_history_store.hpp"

#include <algorithm>
#include <stdexcept>

namespace gaitdds::sensor_bridge {

ImuHistoryStore::ImuHistoryStore(const std::vector<std::string>& device_ids, std::size_t samples_per_device)
    : capacity_(samples_per_device) {
  if (capacity_ == 0 || capacity_ > msg::IMU_HISTORY_MAX_SAMPLES) {
    throw std::invalid_argument("a history of " + std::to_string(capacity_) + " samples: must be 1.." +
                                std::to_string(msg::IMU_HISTORY_MAX_SAMPLES));
  }
  for (const std::string& id : device_ids) {
    rings_[id].samples.resize(capacity_);
  }
}

void ImuHistoryStore::keep(const msg::ImuSample& sample) {
  std::lock_guard lock(mutex_);
  const auto found = rings_.find(sample.device_id().c_str());
  if (found == rings_.end()) {
    return;  // not a configured device: the bridge publishes none
  }
  Ring& ring = found->second;
  ring.samples[ring.next] = sample;
  ring.next = (ring.next + 1) % capacity_;
  ring.count = std::min(ring.count + 1, capacity_);
}

msg::ImuHistory ImuHistoryStore::history_of(const std::string& device_id) const {
  msg::ImuHistory history;
  history.device_id(device_id);
  std::lock_guard lock(mutex_);
  const auto found = rings_.find(device_id);
  if (found == rings_.end()) {
    return history;
  }
  const Ring& ring = found->second;
  history.samples().reserve(ring.count);
  const std::size_t oldest = (ring.next + capacity_ - ring.count) % capacity_;
  for (std::size_t k = 0; k < ring.count; ++k) {
    history.samples().push_back(ring.samples[(oldest + k) % capacity_]);
  }
  return history;
}

}  // namespace gaitdds::sensor_bridge

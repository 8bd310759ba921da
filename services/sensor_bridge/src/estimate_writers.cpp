#include "gaitdds/sensor_bridge/estimate_writers.hpp"

#include <algorithm>

namespace gaitdds::sensor_bridge {

void EstimateWriters::matched(const WriterId& writer) { matched_.insert(writer); }

void EstimateWriters::unmatched(const WriterId& writer) {
  matched_.erase(writer);
  not_alive_.erase(writer);
  for (auto& [device, state] : devices_) {
    state.intruders.erase(writer);
  }
}

void EstimateWriters::liveliness_lost(const WriterId& writer) { not_alive_.insert(writer); }

void EstimateWriters::liveliness_regained(const WriterId& writer) { not_alive_.erase(writer); }

bool EstimateWriters::alive(const WriterId& writer) const {
  return matched_.contains(writer) && !not_alive_.contains(writer);
}

EstimateWriters::Sample EstimateWriters::on_sample(const std::string& device, const WriterId& writer) {
  PerDevice& state = devices_[device];
  const bool revived = matched_.contains(writer) && not_alive_.erase(writer) > 0;
  if (state.followed == writer) {
    return revived ? Sample::kRevived : Sample::kFollowed;
  }
  if (!state.followed || !alive(*state.followed)) {
    state.followed = writer;
    state.intruders.erase(writer);
    return Sample::kAdopted;
  }
  state.intruders.insert(writer);
  ++intruder_samples_;
  return Sample::kIntruder;
}

bool EstimateWriters::followed_alive(const std::string& device) const {
  const auto found = devices_.find(device);
  return found != devices_.end() && found->second.followed && alive(*found->second.followed);
}

bool EstimateWriters::intruded(const std::string& device) const {
  const auto found = devices_.find(device);
  if (found == devices_.end() || !followed_alive(device)) {
    return false;
  }
  return std::any_of(found->second.intruders.begin(), found->second.intruders.end(),
                     [this](const WriterId& w) { return alive(w); });
}

}  // namespace gaitdds::sensor_bridge

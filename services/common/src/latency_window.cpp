#include "gaitdds/service/latency_window.hpp"

#include <algorithm>

namespace gaitdds::service {

void LatencyWindow::add(double latency_us) {
  std::lock_guard lock(mutex_);
  if (values_us_.size() < values_us_.capacity()) {
    values_us_.push_back(latency_us);
  }
}

LatencySummary LatencyWindow::take() {
  {
    std::lock_guard lock(mutex_);
    scratch_.swap(values_us_);
    values_us_.clear();
    values_us_.reserve(scratch_.capacity());
  }
  LatencySummary summary;
  summary.count = scratch_.size();
  if (!scratch_.empty()) {
    const auto middle = scratch_.begin() + static_cast<std::ptrdiff_t>(scratch_.size() / 2);
    std::nth_element(scratch_.begin(), middle, scratch_.end());
    summary.median_us = *middle;
    summary.max_us = *std::max_element(scratch_.begin(), scratch_.end());
  }
  scratch_.clear();
  return summary;
}

}  // namespace gaitdds::service

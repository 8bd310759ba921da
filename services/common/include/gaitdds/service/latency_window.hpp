#pragma once

#include <cstddef>
#include <mutex>
#include <vector>

namespace gaitdds::service {

struct LatencySummary {
  double median_us = 0.0;
  double max_us = 0.0;
  std::size_t count = 0;
};

// Latencies of one status period. add() is called per sample on the hot
// path (no allocation once the buffer has grown); take() at 1 Hz.
class LatencyWindow {
 public:
  explicit LatencyWindow(std::size_t capacity = 4096) { values_us_.reserve(capacity); }
  void add(double latency_us);
  // Median and maximum since the last take(); then starts a new period.
  LatencySummary take();

 private:
  std::mutex mutex_;
  std::vector<double> values_us_;
  std::vector<double> scratch_;
};

}  // namespace gaitdds::service

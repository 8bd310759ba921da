#pragma once

// One line per measured set of round trips, shared by gait-latency and
// gait-udp-floor so that bench/latency/run.sh reads both the same way:
//   NAME: N samples, median X us, p99 X us, p99.9 X us, max X us, lost N
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace gaitdds::bench {

inline void print_round_trips(const char* name, std::vector<double> latencies_us, std::size_t sent) {
  std::sort(latencies_us.begin(), latencies_us.end());
  const auto at = [&](double q) {
    return latencies_us.empty()
               ? NAN
               : latencies_us[std::min(
                     latencies_us.size() - 1,
                     static_cast<std::size_t>(std::ceil(q * static_cast<double>(latencies_us.size()))) - 1)];
  };
  std::printf("%s: %zu samples, median %.0f us, p99 %.0f us, p99.9 %.0f us, max %.0f us, lost %zu\n", name,
              latencies_us.size(), at(0.5), at(0.99), at(0.999), latencies_us.empty() ? NAN : latencies_us.back(),
              sent - latencies_us.size());
}

}  // namespace gaitdds::bench

#pragma once

#include <cstdint>
#include <string>

namespace gaitdds::service {

// CLOCK_REALTIME in ns since the Unix epoch: the host_time_ns of the topics.
[[nodiscard]] std::int64_t realtime_ns();
// CLOCK_MONOTONIC in ns: for ages and timeouts, immune to clock steps.
[[nodiscard]] std::int64_t monotonic_ns();
[[nodiscard]] std::string host_name();

}  // namespace gaitdds::service

#pragma once

#include <chrono>
#include <cstdint>

namespace gaitdds::service {

// At most one log line per interval for one kind of problem, so that a
// stream of bad frames at 200 Hz is one line a second with a count, not a
// flood. The counters that matter are kept elsewhere; this only paces logs.
class RateLimitedLog {
 public:
  explicit RateLimitedLog(std::chrono::milliseconds interval = std::chrono::milliseconds(1000)) : interval_(interval) {}

  // True when a line may be written now; `suppressed` then holds how many
  // were held back since the last one.
  bool allow(std::uint64_t& suppressed) {
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) {
      ++suppressed_;
      return false;
    }
    next_ = now + interval_;
    suppressed = suppressed_;
    suppressed_ = 0;
    return true;
  }

 private:
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point next_{};
  std::uint64_t suppressed_ = 0;
};

}  // namespace gaitdds::service

#pragma once

#include <string>

#include "gaitdds/service/rate_limited_log.hpp"

namespace gaitdds::service {

// The latest problem a service met, for its next gait/status message, and
// its log lines, at most one a second per kind of problem. Not thread-safe:
// the owner holds its lock around every call.
class ServiceWarnings {
 public:
  // Remembers `text` and logs it as a warning unless `log` was used less
  // than its interval ago (then it is counted, and the next line says so).
  void warn(RateLimitedLog& log, const std::string& text);
  // Remembers and logs `text` at once (a state change worth every line).
  void warn_now(const std::string& text);
  [[nodiscard]] bool any() const { return !latest_.empty(); }
  // The latest warning since the previous call ("" if none), and forgets it.
  [[nodiscard]] std::string take();

 private:
  std::string latest_;
};

}  // namespace gaitdds::service

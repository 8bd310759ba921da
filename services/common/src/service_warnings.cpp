#include "gaitdds/service/service_warnings.hpp"

#include <spdlog/spdlog.h>

#include <utility>

namespace gaitdds::service {

void ServiceWarnings::warn(RateLimitedLog& log, const std::string& text) {
  latest_ = text;
  std::uint64_t suppressed = 0;
  if (log.allow(suppressed)) {
    spdlog::warn("{}{}", text, suppressed > 0 ? " (+" + std::to_string(suppressed) + " similar)" : "");
  }
}

void ServiceWarnings::warn_now(const std::string& text) {
  latest_ = text;
  spdlog::warn("{}", text);
}

std::string ServiceWarnings::take() { return std::exchange(latest_, std::string()); }

}  // namespace gaitdds::service

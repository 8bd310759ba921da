#include "gaitdds/core/online/sample_rate_monitor.hpp"

#include <cmath>
#include <stdexcept>

namespace gaitdds::core::online {

SampleRateMonitor::SampleRateMonitor(double expected_hz, double tolerance, double span_s)
    : expected_hz_(expected_hz), tolerance_(tolerance), span_us_(static_cast<std::uint64_t>(span_s * 1e6)) {
  if (!(expected_hz > 0.0) || !(tolerance > 0.0 && tolerance < 1.0) || !(span_s > 0.0)) {
    throw std::invalid_argument("sample rate monitor: expected rate, tolerance and span must be positive");
  }
  // Twice the expected samples per span: a rate up to 2x still spans half of it.
  ring_.resize(static_cast<std::size_t>(std::ceil(2.0 * expected_hz * span_s)) + 2);
}

void SampleRateMonitor::restart() { count_ = 0; }

bool SampleRateMonitor::add(std::uint32_t seq, std::uint64_t mcu_time_us) {
  if (count_ > 0 && mcu_time_us <= newest().time_us) {
    restart();
  }
  ring_[next_] = {seq, mcu_time_us};
  next_ = (next_ + 1) % ring_.size();
  count_ = std::min(count_ + 1, ring_.size());
  while (count_ > 2 && newest().time_us - oldest().time_us > span_us_) {
    --count_;
  }
  const std::optional<double> rate = rate_hz();
  return rate && std::abs(*rate - expected_hz_) <= tolerance_ * expected_hz_;
}

std::optional<double> SampleRateMonitor::rate_hz() const {
  if (count_ < 2) {
    return std::nullopt;
  }
  const Stamp& first = oldest();
  const Stamp& last = newest();
  const std::uint64_t elapsed_us = last.time_us - first.time_us;
  if (2 * elapsed_us < span_us_) {
    return std::nullopt;
  }
  const std::uint32_t samples = last.seq - first.seq;  // modulo 2^32, as the MCU counts
  return static_cast<double>(samples) * 1e6 / static_cast<double>(elapsed_us);
}

}  // namespace gaitdds::core::online

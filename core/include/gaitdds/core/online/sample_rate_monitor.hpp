#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace gaitdds::core::online {

// The MCU's own sample rate, from its sequence numbers and its clock
// (mcu_time_us) over about the last second: models made for 200 Hz give
// wrong answers at 100 or 400 Hz, so an answer is only valid while the rate
// is known and within the tolerance (docs/safety.md). Sequence gaps do not
// bias it: the rate is samples counted by seq over time elapsed.
class SampleRateMonitor {
 public:
  explicit SampleRateMonitor(double expected_hz, double tolerance = 0.02, double span_s = 1.0);

  // Adds one sample; true when the rate over the span is known and within
  // the tolerance. Time that does not advance, or goes back, restarts the
  // measurement (an MCU reset).
  bool add(std::uint32_t seq, std::uint64_t mcu_time_us);
  void restart();
  // The measured rate once the samples span at least half the span.
  [[nodiscard]] std::optional<double> rate_hz() const;
  [[nodiscard]] double expected_hz() const { return expected_hz_; }

 private:
  struct Stamp {
    std::uint32_t seq;
    std::uint64_t time_us;
  };
  [[nodiscard]] const Stamp& oldest() const { return ring_[(next_ + ring_.size() - count_) % ring_.size()]; }
  [[nodiscard]] const Stamp& newest() const { return ring_[(next_ + ring_.size() - 1) % ring_.size()]; }

  double expected_hz_;
  double tolerance_;
  std::uint64_t span_us_;
  std::vector<Stamp> ring_;  // sized once: no allocation per sample
  std::size_t next_ = 0;
  std::size_t count_ = 0;
};

}  // namespace gaitdds::core::online

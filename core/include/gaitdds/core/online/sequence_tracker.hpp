#pragma once

#include <cstdint>
#include <optional>

namespace gaitdds::core::online {

// How a sample's sequence number relates to the previous one of its device.
struct SequenceStep {
  enum class Kind {
    First,      // no sample before (start or after restart())
    InOrder,    // previous + 1
    Gap,        // `missing` samples were lost in between
    Duplicate,  // same as, or a little older than, one already seen: drop it
    Restart,    // far older than the last one: the MCU rebooted and counts from scratch
  };
  Kind kind = Kind::First;
  std::uint32_t missing = 0;  // for Gap
};

// Follows one device's 32-bit sample counter across wrap-around.
class SequenceTracker {
 public:
  // A jump back by more than `restart_after_samples` is a new count, not a late sample.
  explicit SequenceTracker(std::uint32_t restart_after_samples = 200) : restart_after_samples_(restart_after_samples) {}

  SequenceStep next(std::uint32_t seq);
  void restart() { last_.reset(); }
  [[nodiscard]] std::optional<std::uint32_t> last() const { return last_; }

 private:
  std::uint32_t restart_after_samples_;
  std::optional<std::uint32_t> last_;
};

}  // namespace gaitdds::core::online

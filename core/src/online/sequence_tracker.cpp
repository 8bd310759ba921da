#include "gaitdds/core/online/sequence_tracker.hpp"

namespace gaitdds::core::online {

SequenceStep SequenceTracker::next(std::uint32_t seq) {
  if (!last_) {
    last_ = seq;
    return {SequenceStep::Kind::First, 0};
  }
  // Unsigned subtraction is modulo 2^32, so wrap-around needs no special case.
  const std::uint32_t ahead = seq - *last_;
  const std::uint32_t behind = *last_ - seq;
  if (ahead == 1) {
    last_ = seq;
    return {SequenceStep::Kind::InOrder, 0};
  }
  if (ahead == 0 || behind <= restart_after_samples_) {
    return {SequenceStep::Kind::Duplicate, 0};
  }
  last_ = seq;
  if (ahead < 0x8000'0000U) {
    return {SequenceStep::Kind::Gap, ahead - 1};
  }
  return {SequenceStep::Kind::Restart, 0};
}

}  // namespace gaitdds::core::online

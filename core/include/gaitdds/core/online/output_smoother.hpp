#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace gaitdds::core::online {

// A causal moving average of a network's outputs over the last
// `window_samples` samples of one device (fewer right after a reset): the
// mode probabilities averaged over 100 ms instead of one sample's. At a clean
// change of mode the most probable mode follows half a window later. With a
// window of 1 the outputs pass unchanged. The classifier service and the
// offline scoring use this same class, so both average bit for bit alike.
class OutputSmoother {
 public:
  // Throws std::invalid_argument for a window or an output count of 0.
  OutputSmoother(std::size_t window_samples, std::size_t output_count);

  // The mean of `outputs` and of those added before it since the last
  // reset, at most window_samples in all. Valid until the next call.
  // Throws std::invalid_argument when `outputs` is not output_count long.
  std::span<const float> add(std::span<const float> outputs);
  // Forgets the outputs so far: after a gap the old ones belong to another stretch of walking.
  void reset();

  [[nodiscard]] std::size_t window_samples() const { return window_samples_; }

 private:
  std::size_t window_samples_;
  std::size_t output_count_;
  std::vector<float> recent_;  // a ring of window_samples_ rows of output_count_
  std::size_t next_row_ = 0;
  std::size_t rows_filled_ = 0;
  std::vector<float> mean_;
};

// The window of `smoothing_ms` at `sample_rate_hz`, rounded, at least one sample.
[[nodiscard]] std::size_t smoothing_window_samples(double smoothing_ms, double sample_rate_hz);

}  // namespace gaitdds::core::online

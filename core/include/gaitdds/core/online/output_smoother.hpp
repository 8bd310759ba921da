#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "gaitdds/core/model/model.hpp"

namespace gaitdds::core::online {

// A causal moving average of a network's outputs over the last
// `window_samples` samples of one device (fewer right after a reset): the
// mode probabilities averaged over 100 ms instead of one sample's, or the
// estimator's slope alone (outputs from `first_averaged_output` on; those
// before it, the phase vector, pass unchanged). At a clean change of mode the
// most probable mode follows half a window later. With a window of 1 the
// outputs pass unchanged. The services and the offline scoring use this same
// class, so both average bit for bit alike.
class OutputSmoother {
 public:
  // Throws std::invalid_argument for a window or an output count of 0, or a
  // first averaged output past the last.
  OutputSmoother(std::size_t window_samples, std::size_t output_count, std::size_t first_averaged_output = 0);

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
  std::size_t first_averaged_output_;
  std::vector<float> recent_;  // a ring of window_samples_ rows of output_count_
  std::size_t next_row_ = 0;
  std::size_t rows_filled_ = 0;
  std::vector<float> mean_;
};

// The first output an averaging window takes for a network of `kind`: every
// probability of a classifier; only the slope of an estimator, whose phase
// vector would otherwise lag the stride by half the window.
[[nodiscard]] std::size_t first_averaged_output(model::ModelKind kind);

// The window of `smoothing_ms` at `sample_rate_hz`, rounded, at least one sample.
[[nodiscard]] std::size_t smoothing_window_samples(double smoothing_ms, double sample_rate_hz);

}  // namespace gaitdds::core::online

#include "gaitdds/core/online/output_smoother.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gaitdds::core::online {

OutputSmoother::OutputSmoother(std::size_t window_samples, std::size_t output_count, std::size_t first_averaged_output)
    : window_samples_(window_samples), output_count_(output_count), first_averaged_output_(first_averaged_output) {
  if (window_samples == 0 || output_count == 0) {
    throw std::invalid_argument("an output smoother needs a window and outputs of at least 1");
  }
  if (first_averaged_output >= output_count) {
    throw std::invalid_argument("output smoother: the first averaged output " + std::to_string(first_averaged_output) +
                                " is past the last of " + std::to_string(output_count));
  }
  recent_.assign(window_samples * output_count, 0.0F);
  mean_.assign(output_count, 0.0F);
}

std::span<const float> OutputSmoother::add(std::span<const float> outputs) {
  if (outputs.size() != output_count_) {
    throw std::invalid_argument("output smoother: " + std::to_string(outputs.size()) + " outputs, expected " +
                                std::to_string(output_count_));
  }
  std::copy(outputs.begin(), outputs.end(), recent_.begin() + static_cast<std::ptrdiff_t>(next_row_ * output_count_));
  next_row_ = (next_row_ + 1) % window_samples_;
  rows_filled_ = std::min(rows_filled_ + 1, window_samples_);
  std::copy(outputs.begin(), outputs.begin() + static_cast<std::ptrdiff_t>(first_averaged_output_), mean_.begin());
  // Summed afresh from the ring each time: no running sum to drift over hours.
  for (std::size_t k = first_averaged_output_; k < output_count_; ++k) {
    double sum = 0.0;
    for (std::size_t row = 0; row < rows_filled_; ++row) {
      sum += recent_[row * output_count_ + k];
    }
    mean_[k] = static_cast<float>(sum / static_cast<double>(rows_filled_));
  }
  return mean_;
}

void OutputSmoother::reset() {
  next_row_ = 0;
  rows_filled_ = 0;
}

std::size_t first_averaged_output(model::ModelKind kind) {
  return kind == model::ModelKind::Estimator ? model::kEstimatorSlopeOutput : 0;
}

std::size_t smoothing_window_samples(double smoothing_ms, double sample_rate_hz) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(smoothing_ms * sample_rate_hz / 1000.0)));
}

}  // namespace gaitdds::core::online

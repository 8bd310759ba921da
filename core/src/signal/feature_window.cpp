#include "gaitdds/core/signal/feature_window.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gaitdds::core::signal {

FeatureWindow::FeatureWindow(std::size_t length_samples)
    : length_(length_samples), ring_(length_samples * kFeatureCount, 0.0F) {
  if (length_samples == 0) {
    throw std::invalid_argument("feature window: length must be >= 1 sample");
  }
}

void FeatureWindow::push(const FeatureVector& normalized_features) {
  float* row = ring_.data() + next_row_ * kFeatureCount;
  for (std::size_t f = 0; f < kFeatureCount; ++f) {
    row[f] = static_cast<float>(normalized_features[f]);
  }
  next_row_ = (next_row_ + 1) % length_;
  valid_samples_ = std::min(valid_samples_ + 1, length_);
}

void FeatureWindow::invalidate() { valid_samples_ = 0; }

void FeatureWindow::copy_flattened(std::span<float> out) const {
  if (out.size() != flattened_size()) {
    throw std::invalid_argument("feature window: output has " + std::to_string(out.size()) + " elements, need " +
                                std::to_string(flattened_size()));
  }
  // Rows next_row_ .. end are the oldest, then 0 .. next_row_ - 1.
  const auto split = static_cast<std::ptrdiff_t>(next_row_ * kFeatureCount);
  const auto tail = std::copy(ring_.begin() + split, ring_.end(), out.begin());
  std::copy(ring_.begin(), ring_.begin() + split, tail);
}

}  // namespace gaitdds::core::signal

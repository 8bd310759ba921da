#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "gaitdds/core/signal/feature_config.hpp"

namespace gaitdds::core::signal {

// The latest `length` normalised feature vectors (paper II.A: 60 × 6 = 360
// network inputs), stored in float, the networks' input precision.
//
// Flattened layout, oldest first: element [k · 6 + f] is feature f of the
// k-th oldest sample; the newest sample occupies the last 6 elements.
class FeatureWindow {
 public:
  explicit FeatureWindow(std::size_t length_samples);

  void push(const FeatureVector& normalized_features);
  // Marks the window as broken (invalid input, a gap, a reset): it is ready
  // again only after `length` further pushes.
  void invalidate();

  [[nodiscard]] bool ready() const { return valid_samples_ >= length_; }
  [[nodiscard]] std::size_t length_samples() const { return length_; }
  [[nodiscard]] std::size_t flattened_size() const { return length_ * kFeatureCount; }

  // Writes the window oldest-first into `out` (size flattened_size()).
  // Throws std::invalid_argument on a wrong size; does not check ready().
  void copy_flattened(std::span<float> out) const;

 private:
  std::size_t length_;
  std::vector<float> ring_;   // length_ rows of kFeatureCount
  std::size_t next_row_ = 0;  // row the next push writes, i.e. the oldest row
  std::size_t valid_samples_ = 0;
};

}  // namespace gaitdds::core::signal

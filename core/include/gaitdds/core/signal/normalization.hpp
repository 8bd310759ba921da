#pragma once

#include <cstddef>
#include <stdexcept>

#include "gaitdds/core/signal/feature_config.hpp"

namespace gaitdds::core::signal {

// A standard deviation at or below this (in the feature's own unit) means a
// dead or constant channel: normalising by it would blow the feature up.
inline constexpr double kMinFeatureStd = 1e-6;

class NormalizationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Per-device z-score statistics (paper II.C.5), taken over steady level
// walking of that device's own recording. std is the population standard
// deviation (divide by n).
struct NormalizationStats {
  FeatureVector mean{};
  FeatureVector std{};
  std::size_t samples_used = 0;

  // Throws NormalizationError naming the first feature whose mean is not
  // finite or whose std is not finite or ≤ kMinFeatureStd.
  void validate() const;
};

// Accumulates NormalizationStats one feature vector at a time (Welford's
// algorithm), so online calibration and offline tools share one computation.
class NormalizationAccumulator {
 public:
  // Non-finite vectors are not accumulated; they are counted in skipped().
  void add(const FeatureVector& features);
  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] std::size_t skipped() const { return skipped_; }
  // Throws NormalizationError if fewer than min_samples were added or the
  // result does not validate.
  [[nodiscard]] NormalizationStats finish(std::size_t min_samples) const;

 private:
  std::size_t count_ = 0;
  std::size_t skipped_ = 0;
  FeatureVector mean_{};
  FeatureVector sum_squared_deviation_{};
};

// z = (f - mean) / std for one feature vector.
class Normalizer {
 public:
  // Throws NormalizationError when the statistics do not validate.
  explicit Normalizer(const NormalizationStats& stats);

  // Returns false, leaving `out` unspecified, if any input or output is not finite.
  [[nodiscard]] bool apply(const FeatureVector& in, FeatureVector& out) const;

  [[nodiscard]] const NormalizationStats& stats() const { return stats_; }

 private:
  NormalizationStats stats_;
  FeatureVector inverse_std_{};
};

}  // namespace gaitdds::core::signal

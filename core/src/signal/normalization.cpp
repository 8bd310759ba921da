#include "gaitdds/core/signal/normalization.hpp"

#include <cmath>
#include <string>

namespace gaitdds::core::signal {

namespace {
bool is_finite(const FeatureVector& v) {
  for (const double x : v) {
    if (!std::isfinite(x)) {
      return false;
    }
  }
  return true;
}
}  // namespace

void NormalizationStats::validate() const {
  for (std::size_t i = 0; i < kFeatureCount; ++i) {
    const std::string name(kFeatureNames[i]);
    if (!std::isfinite(mean[i])) {
      throw NormalizationError("normalisation: mean of feature " + name + " is not finite");
    }
    if (!std::isfinite(std[i]) || std[i] <= kMinFeatureStd) {
      throw NormalizationError("normalisation: standard deviation of feature " + name + " is " +
                               std::to_string(std[i]) + ", must be finite and > " + std::to_string(kMinFeatureStd) +
                               " (constant or dead channel?)");
    }
  }
}

void NormalizationAccumulator::add(const FeatureVector& features) {
  if (!is_finite(features)) {
    ++skipped_;
    return;
  }
  ++count_;
  const double n = static_cast<double>(count_);
  for (std::size_t i = 0; i < kFeatureCount; ++i) {
    const double delta = features[i] - mean_[i];
    mean_[i] += delta / n;
    sum_squared_deviation_[i] += delta * (features[i] - mean_[i]);
  }
}

NormalizationStats NormalizationAccumulator::finish(std::size_t min_samples) const {
  if (count_ < min_samples || count_ == 0) {
    throw NormalizationError("normalisation: " + std::to_string(count_) + " valid samples of level walking, need " +
                             std::to_string(min_samples == 0 ? 1 : min_samples));
  }
  NormalizationStats stats;
  stats.mean = mean_;
  stats.samples_used = count_;
  for (std::size_t i = 0; i < kFeatureCount; ++i) {
    stats.std[i] = std::sqrt(sum_squared_deviation_[i] / static_cast<double>(count_));
  }
  stats.validate();
  return stats;
}

Normalizer::Normalizer(const NormalizationStats& stats) : stats_(stats) {
  stats_.validate();
  for (std::size_t i = 0; i < kFeatureCount; ++i) {
    inverse_std_[i] = 1.0 / stats_.std[i];
  }
}

bool Normalizer::apply(const FeatureVector& in, FeatureVector& out) const {
  for (std::size_t i = 0; i < kFeatureCount; ++i) {
    out[i] = (in[i] - stats_.mean[i]) * inverse_std_[i];
  }
  return is_finite(out);
}

}  // namespace gaitdds::core::signal

#include "gaitdds/core/signal/preprocessor.hpp"

namespace gaitdds::core::signal {

Preprocessor::Preprocessor(const FeatureConfig& config)
    : config_(config), extractor_(config), window_(config.window_length_samples) {}

Preprocessor::Preprocessor(const FeatureConfig& config, const NormalizationStats& stats) : Preprocessor(config) {
  set_normalization(stats);
}

void Preprocessor::set_normalization(const NormalizationStats& stats) {
  normalizer_.emplace(stats);
  window_.invalidate();
}

void Preprocessor::reset() {
  extractor_.reset();
  window_.invalidate();
  last_features_.reset();
}

PreprocessStatus Preprocessor::step(const SagittalSample& sample) {
  last_features_ = extractor_.step(sample);
  if (!last_features_) {
    ++invalid_samples_;
    window_.invalidate();
    return PreprocessStatus::InvalidInput;
  }
  if (!normalizer_) {
    return PreprocessStatus::Uncalibrated;
  }
  FeatureVector normalized;
  if (!normalizer_->apply(*last_features_, normalized)) {
    ++invalid_samples_;
    window_.invalidate();
    return PreprocessStatus::InvalidInput;
  }
  window_.push(normalized);
  return window_.ready() ? PreprocessStatus::WindowReady : PreprocessStatus::WindowFilling;
}

std::vector<std::optional<FeatureVector>> extract_features(const FeatureConfig& config,
                                                           std::span<const SagittalSample> samples) {
  FeatureExtractor extractor(config);
  std::vector<std::optional<FeatureVector>> features;
  features.reserve(samples.size());
  for (const auto& sample : samples) {
    features.push_back(extractor.step(sample));
  }
  return features;
}

WindowBatch build_windows(const FeatureConfig& config, const NormalizationStats& stats,
                          std::span<const SagittalSample> samples) {
  Preprocessor preprocessor(config, stats);
  WindowBatch batch;
  batch.input_size = config.network_input_size();
  batch.status.reserve(samples.size());
  // At most one row per sample; reserving avoids re-copying a buffer that
  // reaches hundreds of MB for a training set.
  batch.inputs.reserve(samples.size() * batch.input_size);
  batch.sample_indices.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const PreprocessStatus status = preprocessor.step(samples[i]);
    batch.status.push_back(status);
    if (status == PreprocessStatus::WindowReady) {
      const std::size_t offset = batch.inputs.size();
      batch.inputs.resize(offset + batch.input_size);
      preprocessor.window().copy_flattened(std::span<float>(batch.inputs).subspan(offset, batch.input_size));
      batch.sample_indices.push_back(i);
    }
  }
  return batch;
}

}  // namespace gaitdds::core::signal

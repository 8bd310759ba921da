#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "gaitdds/core/signal/feature_config.hpp"
#include "gaitdds/core/signal/feature_extractor.hpp"
#include "gaitdds/core/signal/feature_window.hpp"
#include "gaitdds/core/signal/normalization.hpp"
#include "gaitdds/core/signal/sagittal_sample.hpp"

namespace gaitdds::core::signal {

enum class PreprocessStatus {
  WindowReady,    // window() holds `window_length` consecutive valid samples
  WindowFilling,  // fewer valid samples than the window length since start/reset/invalid input
  Uncalibrated,   // features computed, but no normalisation statistics yet
  InvalidInput,   // the sample had NaN/Inf; it was rejected and the window restarts
};

// The whole per-device input path of both networks: sagittal sample →
// six features → normalisation → 60 × 6 window. One instance per device.
// Services call step() per sample; offline tools call build_windows(), which
// runs this same class, so streaming and batch results are identical.
class Preprocessor {
 public:
  explicit Preprocessor(const FeatureConfig& config);
  Preprocessor(const FeatureConfig& config, const NormalizationStats& stats);

  PreprocessStatus step(const SagittalSample& sample);

  // Installs (or replaces) the per-device normalisation; the window restarts
  // because earlier entries were normalised differently or not at all.
  void set_normalization(const NormalizationStats& stats);
  // Forgets all signal history (filters and window); keeps the normalisation.
  void reset();

  [[nodiscard]] const FeatureWindow& window() const { return window_; }
  // Raw (unnormalised) features of the last valid sample, e.g. for online calibration.
  [[nodiscard]] const std::optional<FeatureVector>& last_features() const { return last_features_; }
  [[nodiscard]] bool calibrated() const { return normalizer_.has_value(); }
  [[nodiscard]] std::uint64_t invalid_samples() const { return invalid_samples_; }
  [[nodiscard]] const FeatureConfig& config() const { return config_; }

 private:
  FeatureConfig config_;
  FeatureExtractor extractor_;
  std::optional<Normalizer> normalizer_;
  FeatureWindow window_;
  std::optional<FeatureVector> last_features_;
  std::uint64_t invalid_samples_ = 0;
};

// Raw features of a whole recording; std::nullopt where the input was not finite.
[[nodiscard]] std::vector<std::optional<FeatureVector>> extract_features(const FeatureConfig& config,
                                                                         std::span<const SagittalSample> samples);

// The network inputs of a whole recording: one row per sample whose window is ready.
struct WindowBatch {
  std::size_t input_size = 0;               // window_length × 6
  std::vector<float> inputs;                // rows × input_size, row-major, oldest sample first in each row
  std::vector<std::size_t> sample_indices;  // per row: the sample that completed the window
  std::vector<PreprocessStatus> status;     // per input sample

  [[nodiscard]] std::size_t rows() const { return sample_indices.size(); }
  [[nodiscard]] std::span<const float> row(std::size_t r) const {
    return std::span<const float>(inputs).subspan(r * input_size, input_size);
  }
};

[[nodiscard]] WindowBatch build_windows(const FeatureConfig& config, const NormalizationStats& stats,
                                        std::span<const SagittalSample> samples);

}  // namespace gaitdds::core::signal

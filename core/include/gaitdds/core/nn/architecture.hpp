#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace gaitdds::core::nn {

enum class Activation { Linear, Relu, Tanh, Softmax };

[[nodiscard]] std::string_view to_string(Activation activation);
// Throws std::invalid_argument quoting the text for an unknown name.
[[nodiscard]] Activation parse_activation(std::string_view name);

struct LayerSpec {
  std::size_t units = 0;
  Activation activation = Activation::Linear;

  friend bool operator==(const LayerSpec&, const LayerSpec&) = default;
};

// A stack of dense layers. The paper's two networks (section II.A–B) are
// provided by estimator() and classifier().
struct Architecture {
  std::size_t inputs = 0;
  std::vector<LayerSpec> layers;

  [[nodiscard]] std::size_t outputs() const { return layers.empty() ? 0 : layers.back().units; }
  [[nodiscard]] std::size_t parameter_count() const;
  // Throws std::invalid_argument: no layers, a zero size, or softmax anywhere but last.
  void validate() const;

  // 360 → 3 × 128 ReLU → 3 linear (x, y, slope).
  [[nodiscard]] static Architecture estimator(std::size_t inputs = 360);
  // 360 → 2 × 128 tanh → 3 softmax (LW, SA, SD). With inputs = 6 it is the no-time-history baseline.
  [[nodiscard]] static Architecture classifier(std::size_t inputs = 360);

  friend bool operator==(const Architecture&, const Architecture&) = default;
};

}  // namespace gaitdds::core::nn

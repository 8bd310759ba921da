#pragma once

#include <span>
#include <vector>

#include "gaitdds/core/model/model.hpp"

namespace gaitdds::core::model {

// Per-sample inference for the services: one window in, the outputs in their
// real units out. All buffers are allocated at construction; predict() does
// not allocate.
class SingleSamplePredictor {
 public:
  explicit SingleSamplePredictor(const Model& model);

  // `window` must have the model's input size (std::invalid_argument otherwise).
  // The returned span stays valid until the next call.
  std::span<const float> predict(std::span<const float> window);

  [[nodiscard]] std::size_t input_size() const { return input_size_; }
  [[nodiscard]] std::size_t output_size() const { return output_.size(); }

 private:
  std::vector<nn::DenseLayer<float>> layers_;
  std::vector<nn::VectorX<float>> activations_;
  std::vector<float> output_;
  std::vector<float> scale_;
  std::vector<float> offset_;
  std::size_t input_size_;
};

}  // namespace gaitdds::core::model

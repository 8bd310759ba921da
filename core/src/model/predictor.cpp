#include "gaitdds/core/model/predictor.hpp"

#include <stdexcept>
#include <string>

#include "gaitdds/core/nn/small_gemv.hpp"

namespace gaitdds::core::model {

namespace {

constexpr Eigen::Index kRowMultiple = 16;  // the row counts nn::small_gemv takes

// The layers with each hidden layer's units rounded up to a multiple of 16:
// the added units have zero weights and bias, so they output 0 (ReLU, tanh
// and linear all map 0 to 0), and the next layer gives them zero weights.
// The outputs are unchanged; the products of every hidden layer take
// small_gemv's fast path. The output layer keeps its size (a softmax over
// added zeros would change it).
std::vector<nn::DenseLayer<float>> padded_for_small_gemv(const std::vector<nn::DenseLayer<float>>& layers) {
  std::vector<nn::DenseLayer<float>> padded;
  Eigen::Index inputs = layers.front().weights.cols();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const nn::DenseLayer<float>& layer = layers[l];
    const Eigen::Index units = layer.weights.rows();
    const Eigen::Index rows = l + 1 == layers.size() ? units : (units + kRowMultiple - 1) / kRowMultiple * kRowMultiple;
    nn::DenseLayer<float> p{nn::MatrixX<float>::Zero(rows, inputs), nn::VectorX<float>::Zero(rows), layer.activation};
    p.weights.topLeftCorner(units, layer.weights.cols()) = layer.weights;
    p.bias.head(units) = layer.bias;
    padded.push_back(std::move(p));
    inputs = rows;
  }
  return padded;
}

}  // namespace

SingleSamplePredictor::SingleSamplePredictor(const Model& model)
    : layers_(padded_for_small_gemv(model.network.layers())),
      output_(model.network.architecture().outputs()),
      input_size_(model.network.architecture().inputs) {
  for (const auto& layer : layers_) {
    activations_.emplace_back(layer.weights.rows());
  }
  for (std::size_t i = 0; i < output_.size(); ++i) {
    scale_.push_back(static_cast<float>(model.scaling.std[i]));
    offset_.push_back(static_cast<float>(model.scaling.mean[i]));
  }
}

std::span<const float> SingleSamplePredictor::predict(std::span<const float> window) {
  if (window.size() != input_size_) {
    throw std::invalid_argument("predictor: window has " + std::to_string(window.size()) + " values, model takes " +
                                std::to_string(input_size_));
  }
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    nn::VectorX<float>& out = activations_[l];
    const auto& w = layers_[l].weights;
    const float* in = l == 0 ? window.data() : activations_[l - 1].data();
    if (!nn::small_gemv(w.data(), static_cast<std::size_t>(w.rows()), static_cast<std::size_t>(w.cols()), in,
                        out.data())) {
      out.noalias() = w * Eigen::Map<const nn::VectorX<float>>(in, w.cols());
    }
    out += layers_[l].bias;
    nn::apply_activation(layers_[l].activation, out);
  }
  const nn::VectorX<float>& last = activations_.back();
  for (std::size_t i = 0; i < output_.size(); ++i) {
    output_[i] = last(static_cast<Eigen::Index>(i)) * scale_[i] + offset_[i];
  }
  return output_;
}

}  // namespace gaitdds::core::model

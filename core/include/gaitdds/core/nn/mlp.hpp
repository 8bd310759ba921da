#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "gaitdds/core/nn/architecture.hpp"

namespace gaitdds::core::nn {

template <typename Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;  // column-major
template <typename Scalar>
using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

template <typename Scalar>
struct DenseLayer {
  MatrixX<Scalar> weights;  // units × fan_in
  VectorX<Scalar> bias;     // units
  Activation activation = Activation::Linear;
};

// Applies `activation` in place to pre-activations, one column per sample.
template <typename Derived>
void apply_activation(Activation activation, Eigen::MatrixBase<Derived>& values) {
  using Scalar = typename Derived::Scalar;
  switch (activation) {
    case Activation::Linear:
      return;
    case Activation::Relu:
      values = values.cwiseMax(Scalar(0));
      return;
    case Activation::Tanh:
      values = values.array().tanh().matrix();
      return;
    case Activation::Softmax:
      for (Eigen::Index c = 0; c < values.cols(); ++c) {
        auto column = values.col(c);
        column = (column.array() - column.maxCoeff()).exp().matrix();
        column /= column.sum();
      }
      return;
  }
}

// Reusable layer outputs for Mlp::forward, one matrix per layer so that each
// keeps its size: Eigen reallocates on any size change, and re-allocating (and
// page-faulting) megabytes per batch costs more than the products themselves.
template <typename Scalar>
struct ForwardBuffers {
  std::vector<MatrixX<Scalar>> layer_outputs;
};

// A dense feed-forward network. Samples are columns: a batch of B inputs is
// an (inputs × B) matrix, which is exactly the memory of a row-major
// (B × inputs) WindowBatch, so windows feed in without a copy.
template <typename Scalar>
class Mlp {
 public:
  using Matrix = MatrixX<Scalar>;

  // All weights and biases zero; see initialize_glorot_uniform().
  explicit Mlp(const Architecture& architecture);

  // Glorot-uniform weights, U(±sqrt(6 / (fan_in + fan_out))), zero biases.
  // Deterministic for a seed on every platform.
  void initialize_glorot_uniform(std::uint64_t seed);

  [[nodiscard]] Matrix forward(const Eigen::Ref<const Matrix>& inputs) const;
  // The same into caller-owned buffers; returns the last layer's output.
  const Matrix& forward(const Eigen::Ref<const Matrix>& inputs, ForwardBuffers<Scalar>& buffers) const;

  [[nodiscard]] const Architecture& architecture() const { return architecture_; }
  [[nodiscard]] std::vector<DenseLayer<Scalar>>& layers() { return layers_; }
  [[nodiscard]] const std::vector<DenseLayer<Scalar>>& layers() const { return layers_; }

  template <typename Other>
  [[nodiscard]] Mlp<Other> cast() const {
    Mlp<Other> other(architecture_);
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      other.layers()[l].weights = layers_[l].weights.template cast<Other>();
      other.layers()[l].bias = layers_[l].bias.template cast<Other>();
    }
    return other;
  }

 private:
  Architecture architecture_;
  std::vector<DenseLayer<Scalar>> layers_;
};

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace gaitdds::core::nn

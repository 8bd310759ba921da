#include "gaitdds/core/nn/mlp.hpp"

#include <cmath>

#include "gaitdds/core/nn/random.hpp"

namespace gaitdds::core::nn {

template <typename Scalar>
Mlp<Scalar>::Mlp(const Architecture& architecture) : architecture_(architecture) {
  architecture_.validate();
  Eigen::Index fan_in = static_cast<Eigen::Index>(architecture_.inputs);
  for (const auto& spec : architecture_.layers) {
    const auto units = static_cast<Eigen::Index>(spec.units);
    layers_.push_back({Matrix::Zero(units, fan_in), VectorX<Scalar>::Zero(units), spec.activation});
    fan_in = units;
  }
}

template <typename Scalar>
void Mlp<Scalar>::initialize_glorot_uniform(std::uint64_t seed) {
  Rng rng(seed);
  for (auto& layer : layers_) {
    const double limit = std::sqrt(6.0 / static_cast<double>(layer.weights.rows() + layer.weights.cols()));
    // Column-major fill order is part of the reproducibility contract.
    for (Eigen::Index c = 0; c < layer.weights.cols(); ++c) {
      for (Eigen::Index r = 0; r < layer.weights.rows(); ++r) {
        layer.weights(r, c) = static_cast<Scalar>((2.0 * rng.uniform() - 1.0) * limit);
      }
    }
    layer.bias.setZero();
  }
}

template <typename Scalar>
typename Mlp<Scalar>::Matrix Mlp<Scalar>::forward(const Eigen::Ref<const Matrix>& inputs) const {
  ForwardBuffers<Scalar> buffers;
  forward(inputs, buffers);
  return std::move(buffers.layer_outputs.back());
}

template <typename Scalar>
const typename Mlp<Scalar>::Matrix& Mlp<Scalar>::forward(const Eigen::Ref<const Matrix>& inputs,
                                                         ForwardBuffers<Scalar>& buffers) const {
  buffers.layer_outputs.resize(layers_.size());
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const auto& layer = layers_[l];
    Matrix& out = buffers.layer_outputs[l];
    if (l == 0) {
      out.noalias() = layer.weights * inputs;
    } else {
      out.noalias() = layer.weights * buffers.layer_outputs[l - 1];
    }
    out.colwise() += layer.bias;
    apply_activation(layer.activation, out);
  }
  return buffers.layer_outputs.back();
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace gaitdds::core::nn

#pragma once

#include <vector>

#include "gaitdds/core/nn/mlp.hpp"
#include "gaitdds/core/nn/random.hpp"
#include "gaitdds/offline/training/network_types.hpp"

namespace gaitdds::offline::training {

template <typename Scalar>
struct Gradients {
  std::vector<MatrixX<Scalar>> weights;
  std::vector<VectorX<Scalar>> bias;
};

// One training step's forward and backward pass over a batch (samples are
// columns). Keeps its buffers between batches, so steady-state training does
// not allocate.
template <typename Scalar>
class Backpropagation {
 public:
  using Matrix = MatrixX<Scalar>;

  // Forward pass that keeps what backward() needs. With dropout_rate > 0 every
  // hidden layer's output is multiplied by a fresh mask of 0 (probability
  // dropout_rate) and 1 / (1 − dropout_rate): inverted dropout, so inference
  // needs no rescaling. The output layer never drops. Returns the outputs.
  const Matrix& forward(const Mlp<Scalar>& net, const Eigen::Ref<const Matrix>& inputs, double dropout_rate, Rng& rng);

  // Gradients of the loss with respect to every weight and bias, given the
  // gradient with respect to the output layer's pre-activations (from
  // loss_and_gradient). `inputs` must be the batch of the last forward().
  const Gradients<Scalar>& backward(const Mlp<Scalar>& net, const Eigen::Ref<const Matrix>& inputs,
                                    const Matrix& output_pre_activation_gradient);

 private:
  [[nodiscard]] const Matrix& layer_output(std::size_t layer) const {
    return dropout_active_ && layer + 1 < activated_.size() ? dropped_[layer] : activated_[layer];
  }

  std::vector<Matrix> activated_;      // per layer, after the activation function
  std::vector<Matrix> dropout_scale_;  // per hidden layer: 0 or 1 / (1 − rate)
  std::vector<Matrix> dropped_;        // per hidden layer: activated_ ⊙ dropout_scale_
  bool dropout_active_ = false;
  Gradients<Scalar> gradients_;
  Matrix delta_;
  Matrix previous_delta_;
};

extern template class Backpropagation<float>;
extern template class Backpropagation<double>;

}  // namespace gaitdds::offline::training

#include "gaitdds/offline/training/backprop.hpp"

namespace gaitdds::offline::training {

template <typename Scalar>
const typename Backpropagation<Scalar>::Matrix& Backpropagation<Scalar>::forward(const Mlp<Scalar>& net,
                                                                                 const Eigen::Ref<const Matrix>& inputs,
                                                                                 double dropout_rate, Rng& rng) {
  const auto& layers = net.layers();
  activated_.resize(layers.size());
  dropout_active_ = dropout_rate > 0.0;
  if (dropout_active_) {
    dropout_scale_.resize(layers.size() - 1);
    dropped_.resize(layers.size() - 1);
  }
  const auto keep_scale = static_cast<Scalar>(1.0 / (1.0 - dropout_rate));

  for (std::size_t l = 0; l < layers.size(); ++l) {
    Matrix& out = activated_[l];
    if (l == 0) {
      out.noalias() = layers[l].weights * inputs;
    } else {
      out.noalias() = layers[l].weights * layer_output(l - 1);
    }
    out.colwise() += layers[l].bias;
    apply_activation(layers[l].activation, out);

    if (dropout_active_ && l + 1 < layers.size()) {
      Matrix& scale = dropout_scale_[l];
      scale.resize(out.rows(), out.cols());
      for (Eigen::Index i = 0; i < scale.size(); ++i) {
        scale.data()[i] = rng.uniform() < dropout_rate ? Scalar(0) : keep_scale;
      }
      dropped_[l] = out.cwiseProduct(scale);
    }
  }
  return activated_.back();
}

template <typename Scalar>
const Gradients<Scalar>& Backpropagation<Scalar>::backward(const Mlp<Scalar>& net,
                                                           const Eigen::Ref<const Matrix>& inputs,
                                                           const Matrix& output_pre_activation_gradient) {
  const auto& layers = net.layers();
  gradients_.weights.resize(layers.size());
  gradients_.bias.resize(layers.size());
  delta_ = output_pre_activation_gradient;

  for (std::size_t l = layers.size(); l-- > 0;) {
    if (l == 0) {
      gradients_.weights[l].noalias() = delta_ * inputs.transpose();
    } else {
      gradients_.weights[l].noalias() = delta_ * layer_output(l - 1).transpose();
    }
    gradients_.bias[l] = delta_.rowwise().sum();
    if (l == 0) {
      break;
    }
    // Back through layer l's weights, then layer l−1's dropout and activation.
    previous_delta_.noalias() = layers[l].weights.transpose() * delta_;
    if (dropout_active_) {
      previous_delta_.array() *= dropout_scale_[l - 1].array();
    }
    const Matrix& a = activated_[l - 1];
    switch (layers[l - 1].activation) {
      case Activation::Relu:
        previous_delta_.array() *= (a.array() > Scalar(0)).template cast<Scalar>();
        break;
      case Activation::Tanh:
        previous_delta_.array() *= Scalar(1) - a.array().square();
        break;
      default:  // linear; softmax cannot be a hidden layer (Architecture::validate)
        break;
    }
    delta_.swap(previous_delta_);
  }
  return gradients_;
}

template class Backpropagation<float>;
template class Backpropagation<double>;

}  // namespace gaitdds::offline::training

#include "gaitdds/offline/training/adam.hpp"

#include <cmath>

namespace gaitdds::offline::training {

template <typename Scalar>
AdamOptimizer<Scalar>::AdamOptimizer(const Mlp<Scalar>& net, const AdamOptions& options) : options_(options) {
  for (const auto& layer : net.layers()) {
    weight_m_.push_back(MatrixX<Scalar>::Zero(layer.weights.rows(), layer.weights.cols()));
    weight_v_.push_back(weight_m_.back());
    bias_m_.push_back(VectorX<Scalar>::Zero(layer.bias.size()));
    bias_v_.push_back(bias_m_.back());
  }
}

template <typename Scalar>
template <typename Param, typename Grad>
void AdamOptimizer<Scalar>::update(Param& parameter, const Grad& gradient, Param& first_moment, Param& second_moment,
                                   Scalar step_size) {
  const auto beta1 = static_cast<Scalar>(options_.beta1);
  const auto beta2 = static_cast<Scalar>(options_.beta2);
  const auto epsilon = static_cast<Scalar>(options_.epsilon);
  first_moment = beta1 * first_moment + (Scalar(1) - beta1) * gradient;
  second_moment = beta2 * second_moment + (Scalar(1) - beta2) * gradient.cwiseProduct(gradient);
  parameter.array() -= step_size * first_moment.array() / (second_moment.array().sqrt() + epsilon);
}

template <typename Scalar>
void AdamOptimizer<Scalar>::step(Mlp<Scalar>& net, const Gradients<Scalar>& gradients) {
  ++step_;
  const double t = static_cast<double>(step_);
  const auto step_size = static_cast<Scalar>(options_.learning_rate * std::sqrt(1.0 - std::pow(options_.beta2, t)) /
                                             (1.0 - std::pow(options_.beta1, t)));
  const auto decay = static_cast<Scalar>(1.0 - options_.learning_rate * options_.weight_decay);
  auto& layers = net.layers();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    if (options_.weight_decay > 0.0) {
      layers[l].weights *= decay;
    }
    update(layers[l].weights, gradients.weights[l], weight_m_[l], weight_v_[l], step_size);
    update(layers[l].bias, gradients.bias[l], bias_m_[l], bias_v_[l], step_size);
  }
}

template class AdamOptimizer<float>;
template class AdamOptimizer<double>;

}  // namespace gaitdds::offline::training

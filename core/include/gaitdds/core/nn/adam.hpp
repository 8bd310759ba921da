#pragma once

#include <cstdint>
#include <vector>

#include "gaitdds/core/nn/backprop.hpp"

namespace gaitdds::core::nn {

struct AdamOptions {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-7;  // TensorFlow/Keras default, as in the paper's set-up
};

// Adam (Kingma & Ba) in the form TensorFlow uses: the bias correction is
// folded into the step size, lr_t = lr · sqrt(1 − β2^t) / (1 − β1^t), and
// θ −= lr_t · m / (sqrt(v) + ε).
template <typename Scalar>
class AdamOptimizer {
 public:
  AdamOptimizer(const Mlp<Scalar>& net, const AdamOptions& options);

  void step(Mlp<Scalar>& net, const Gradients<Scalar>& gradients);
  [[nodiscard]] std::uint64_t steps() const { return step_; }

 private:
  template <typename Param, typename Grad>
  void update(Param& parameter, const Grad& gradient, Param& first_moment, Param& second_moment, Scalar step_size);

  AdamOptions options_;
  std::uint64_t step_ = 0;
  std::vector<MatrixX<Scalar>> weight_m_, weight_v_;
  std::vector<VectorX<Scalar>> bias_m_, bias_v_;
};

extern template class AdamOptimizer<float>;
extern template class AdamOptimizer<double>;

}  // namespace gaitdds::core::nn

#pragma once

#include <cstdint>
#include <vector>

#include "gaitdds/offline/training/backprop.hpp"
#include "gaitdds/offline/training/network_types.hpp"

namespace gaitdds::offline::training {

// Adam (Kingma & Ba) in the form TensorFlow uses: the bias correction is
// folded into the step size, lr_t = lr · sqrt(1 − β2^t) / (1 − β1^t), and
// θ −= lr_t · m / (sqrt(v) + ε); with weight_decay, the weights first shrink
// by lr · weight_decay of themselves (AdamW, decoupled from the gradient).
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

}  // namespace gaitdds::offline::training

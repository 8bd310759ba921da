#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "gaitdds/core/nn/mlp.hpp"
#include "gaitdds/offline/training/network_types.hpp"

namespace gaitdds::offline::training {

// Throws std::invalid_argument if `kind` cannot train an output layer with
// this activation (cross-entropy needs softmax; MSE cannot use softmax).
void check_loss_fits_output(LossKind kind, Activation output_activation);

// Sums that make up a loss over any number of batches, so a data set
// evaluated in chunks gets exactly the loss of one big batch. The masked MSE
// leaves out targets whose mask is 0; the cross-entropy reads a sample's
// weight from its mask (every row the same; ModeBalancing::Weight) and is the
// weighted mean then.
class LossAccumulator {
 public:
  LossAccumulator(LossKind kind, std::size_t outputs);

  // outputs, targets, mask: outputs × batch; an empty mask means all targets known.
  template <typename Scalar>
  void add(const MatrixX<Scalar>& outputs, const Eigen::Ref<const MatrixX<Scalar>>& targets,
           const Eigen::Ref<const MatrixX<Scalar>>& mask);

  [[nodiscard]] double value() const;

 private:
  LossKind kind_;
  std::vector<double> error_sum_;     // per output (MSE) or [0] (cross-entropy)
  std::vector<double> target_count_;  // per output (MSE) or [0] = samples
};

// Loss of one batch and its gradient with respect to the output layer's
// pre-activations (what Backpropagation::backward takes).
template <typename Scalar>
Scalar loss_and_gradient(LossKind kind, Activation output_activation, const MatrixX<Scalar>& outputs,
                         const Eigen::Ref<const MatrixX<Scalar>>& targets,
                         const Eigen::Ref<const MatrixX<Scalar>>& mask,
                         MatrixX<Scalar>& output_pre_activation_gradient);

}  // namespace gaitdds::offline::training

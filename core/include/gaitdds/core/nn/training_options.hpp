#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace gaitdds::core::nn {

// How a network was (or is to be) trained. It lives in the real-time library
// because every model file records it; the trainer itself is offline.

enum class LossKind {
  // Per output j: mean of (y − t)² over the samples whose target j is known
  // (mask 1); the loss is the mean of those over the outputs. Without a mask
  // this is the ordinary MSE. A masked target adds nothing to loss or gradient.
  MaskedMeanSquaredError,
  // −mean over samples of Σ_c t_c log p_c, for a softmax output and one-hot targets.
  CategoricalCrossEntropy,
};

[[nodiscard]] std::string_view to_string(LossKind kind);
[[nodiscard]] LossKind parse_loss(std::string_view name);

struct AdamOptions {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-7;  // TensorFlow/Keras default, as in the paper's set-up
  // Decoupled weight decay (AdamW): each step also shrinks every weight (not
  // the biases) by learning_rate · weight_decay of itself. 0: plain Adam, the paper's.
  double weight_decay = 0.0;
};

struct TrainingOptions {
  LossKind loss = LossKind::MaskedMeanSquaredError;
  std::size_t batch_size = 2048;
  std::size_t max_epochs = 500;
  // Epochs without a better validation loss before stopping; the best epoch is
  // kept. 0: no early stopping: exactly max_epochs epochs, the last one kept, and
  // the validation set is optional (its loss is only logged).
  std::size_t patience = 4;
  double dropout_rate = 0.0;
  AdamOptions adam;
  std::uint64_t seed = 1;  // weights, shuffling and dropout
  int threads = 1;         // Eigen threads for the matrix products; 1 gives bit-identical runs

  // The paper's settings (section II.A–B).
  [[nodiscard]] static TrainingOptions paper_estimator();
  [[nodiscard]] static TrainingOptions paper_classifier();
  // Throws std::invalid_argument naming the bad field.
  void validate() const;
};

}  // namespace gaitdds::core::nn

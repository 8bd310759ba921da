#include "gaitdds/core/nn/training_options.hpp"

#include <stdexcept>
#include <string>

namespace gaitdds::core::nn {

std::string_view to_string(LossKind kind) {
  return kind == LossKind::MaskedMeanSquaredError ? "masked_mse" : "categorical_cross_entropy";
}

LossKind parse_loss(std::string_view name) {
  if (name == "masked_mse") {
    return LossKind::MaskedMeanSquaredError;
  }
  if (name == "categorical_cross_entropy") {
    return LossKind::CategoricalCrossEntropy;
  }
  throw std::invalid_argument("unknown loss '" + std::string(name) + "' (masked_mse, categorical_cross_entropy)");
}

TrainingOptions TrainingOptions::paper_estimator() { return TrainingOptions{}; }

TrainingOptions TrainingOptions::paper_classifier() {
  TrainingOptions options;
  options.loss = LossKind::CategoricalCrossEntropy;
  options.batch_size = 256;
  options.patience = 10;
  options.dropout_rate = 0.15;
  return options;
}

void TrainingOptions::validate() const {
  if (batch_size == 0) {
    throw std::invalid_argument("training: batch_size must be >= 1");
  }
  if (max_epochs == 0) {
    throw std::invalid_argument("training: max_epochs must be >= 1");
  }
  if (!(dropout_rate >= 0.0 && dropout_rate < 1.0)) {
    throw std::invalid_argument("training: dropout_rate must be in [0, 1)");
  }
  if (!(adam.learning_rate > 0.0) || !(adam.beta1 >= 0.0 && adam.beta1 < 1.0) ||
      !(adam.beta2 >= 0.0 && adam.beta2 < 1.0) || !(adam.epsilon > 0.0)) {
    throw std::invalid_argument("training: learning_rate and epsilon must be > 0, beta1 and beta2 in [0, 1)");
  }
  if (!(adam.weight_decay >= 0.0 && adam.weight_decay < 1.0)) {
    throw std::invalid_argument("training: weight_decay must be in [0, 1)");
  }
  if (threads < 1) {
    throw std::invalid_argument("training: threads must be >= 1");
  }
}

}  // namespace gaitdds::core::nn

#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gaitdds/core/nn/mlp.hpp"
#include "gaitdds/core/nn/training_options.hpp"
#include "gaitdds/core/signal/feature_config.hpp"

namespace gaitdds::core::model {

enum class ModelKind {
  Estimator,   // outputs phase_x, phase_y, slope_deg
  Classifier,  // outputs the probabilities of LW, SA, SD
};
[[nodiscard]] std::string to_string(ModelKind kind);
[[nodiscard]] ModelKind parse_model_kind(const std::string& text);
// The outputs a model of `kind` must have, in this order: what the services
// read them as (estimator: phase_x, phase_y, slope_deg; classifier: the
// probabilities of LW, SA, SD, indexed like LocomotionMode).
[[nodiscard]] const std::vector<std::string>& required_output_names(ModelKind kind);
// Where an estimator's slope_deg stands among its outputs.
inline constexpr std::size_t kEstimatorSlopeOutput = 2;

// Per-output z-scoring of the training targets, stored with the model and
// undone at inference: y = y_net · std + mean. Identity for classifiers.
struct OutputScaling {
  std::vector<double> mean;
  std::vector<double> std;

  [[nodiscard]] static OutputScaling identity(std::size_t outputs);
  // Mean and population std per output over its known targets (mask 1, or all
  // when the mask is empty). An output with no known target, or σ < 1e-9,
  // keeps σ = 1 so that it passes through unscaled.
  [[nodiscard]] static OutputScaling fit(const nn::MatrixX<float>& targets, const nn::MatrixX<float>& mask);

  void normalize_in_place(nn::MatrixX<float>& targets) const;
  void restore_in_place(nn::MatrixX<float>& outputs) const;
};

// Where a model came from; written into the model file for the record.
struct TrainingMetadata {
  std::vector<std::string> data;  // recordings it was trained on
  std::uint64_t seed = 0;
  std::size_t epochs_run = 0;
  std::size_t best_epoch = 0;
  double train_loss = 0.0;       // at the best epoch
  double validation_loss = 0.0;  // at the best epoch
  std::string created_utc;       // ISO 8601
  nn::TrainingOptions options;
};

// A trained network with everything needed to use it correctly.
struct Model {
  std::string model_id;
  ModelKind kind = ModelKind::Estimator;
  signal::FeatureConfig features;
  std::vector<std::string> output_names;
  OutputScaling scaling;
  TrainingMetadata training;
  nn::Mlp<float> network{nn::Architecture::estimator()};

  // Throws std::invalid_argument when the parts do not fit together.
  void validate() const;
};

// Network outputs in their real units for a batch (inputs × samples).
[[nodiscard]] nn::MatrixX<float> predict_batch(const Model& model, const Eigen::Ref<const nn::MatrixX<float>>& inputs);

// predict_batch for repeated calls: keeps its buffers between batches.
// `model` must outlive the predictor.
class BatchPredictor {
 public:
  explicit BatchPredictor(const Model& model) : model_(model) {}
  // Valid until the next call.
  const nn::MatrixX<float>& predict(const Eigen::Ref<const nn::MatrixX<float>>& inputs);

 private:
  const Model& model_;
  nn::ForwardBuffers<float> buffers_;
};

// Throws std::invalid_argument naming the first field in which the model's
// feature configuration differs from the one a service or tool runs with.
void check_feature_compatibility(const Model& model, const signal::FeatureConfig& runtime,
                                 const std::string& model_path);

}  // namespace gaitdds::core::model

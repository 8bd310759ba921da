#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitdds/core/io/yaml_config.hpp"
#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/signal/feature_config.hpp"
#include "gaitdds/offline/realtime_names.hpp"
#include "gaitdds/offline/training/augmentation.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/offline/training/trainer.hpp"

namespace gaitdds::offline::training {

enum class NetworkRole { Estimator, Classifier, Baseline };  // baseline: classifier without time history

// What gait-train does, from its YAML file (docs/training.md). Every field
// but model, output, train and validation has the paper's value as default.
struct TrainConfig {
  NetworkRole role = NetworkRole::Estimator;
  std::string model_id;
  std::filesystem::path output;
  std::filesystem::path log;
  std::vector<std::filesystem::path> train;
  std::vector<std::filesystem::path> validation;
  signal::FeatureConfig features;
  // The hidden layers, each the same; unset: the paper's network of the role
  // (estimator 3 × 128 ReLU, classifiers 2 × 128 tanh). The output layer is the role's.
  std::optional<std::size_t> hidden_layers;
  std::optional<std::size_t> hidden_units;
  std::optional<nn::Activation> hidden_activation;
  nn::TrainingOptions options;
  NormalizationScope normalization = NormalizationScope::Recording;
  std::size_t normalization_margin_samples = 258;  // level walking this far from a mode change normalises
  double min_level_walking_s = 5.0;
  bool skip_near_mode_change = false;  // leave transition windows out of training
  bool balance_modes = false;          // classifier: thin LW/SA/SD rows to the rarest mode's count
  bool weight_modes = false;           // classifier: keep every row, weight each mode the same in the loss
  AugmentationOptions augmentation;    // altered copies of the training recordings (not of validation)
  // Estimator: how much the slope's squared error counts against each of the
  // phase vector's two, all three z-scored. 1 weighs the three alike.
  double slope_loss_weight = 1.0;
  // Fine-tuning: start from this model's weights, output scaling and features
  // instead of random weights (empty: train from scratch).
  std::filesystem::path initial_model;

  [[nodiscard]] model::ModelKind kind() const {
    return role == NetworkRole::Estimator ? model::ModelKind::Estimator : model::ModelKind::Classifier;
  }
  [[nodiscard]] nn::Architecture architecture() const;
  [[nodiscard]] ModeBalancing mode_balancing() const {
    return balance_modes ? ModeBalancing::Thin : weight_modes ? ModeBalancing::Weight : ModeBalancing::None;
  }
};

// "<file>: <field>: <problem>", one line.
using TrainConfigError = io::ConfigError;

// Who chooses the data: the file (gait-train: output, train and validation
// required), or a cross-validation, which sets them per fold (the file must
// leave out train, validation, output and log).
enum class DataChoice { FromFile, PerFold };

// Relative paths in the file are taken relative to the file's folder.
[[nodiscard]] TrainConfig load_train_config(const std::filesystem::path& path, DataChoice data = DataChoice::FromFile);

}  // namespace gaitdds::offline::training

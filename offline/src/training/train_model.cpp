#include "gaitdds/offline/training/train_model.hpp"

#include <cmath>
#include <ctime>
#include <string>

#include "gaitdds/core/model/model_file.hpp"

namespace gaitdds::offline::training {
namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

// The targets are z-scored, so the three squared errors count alike. Scaling
// the slope's σ by 1/√w multiplies its normalised error by √w and so its
// squared error, and its share of every gradient the hidden layers get, by w;
// inference undoes the scaling as always.
model::OutputScaling estimator_scaling(const TrainConfig& config, const Dataset& train) {
  model::OutputScaling scaling = model::OutputScaling::fit(train.targets, train.mask);
  scaling.std[model::kEstimatorSlopeOutput] /= std::sqrt(config.slope_loss_weight);
  return scaling;
}

model::Model new_model(const TrainConfig& config, const Dataset& train) {
  model::Model model;
  model.kind = config.kind();
  model.features = config.features;
  model.output_names = model::required_output_names(config.kind());
  model.scaling = config.kind() == model::ModelKind::Estimator ? estimator_scaling(config, train)
                                                               : model::OutputScaling::identity(3);
  model.network = nn::Mlp<float>(config.architecture());
  model.network.initialize_glorot_uniform(config.options.seed);
  return model;
}

model::Model fine_tuning_model(const TrainConfig& config) {
  model::Model model = model::load_model(config.initial_model);
  const std::string where = config.initial_model.string() + ": initial_model: ";
  if (model.kind != config.kind()) {
    throw TrainConfigError(where + "is of kind " + to_string(model.kind) + ", the configuration trains kind " +
                           to_string(config.kind()));
  }
  if (!(model.features == config.features)) {
    throw TrainConfigError(where + "its features (window " + std::to_string(model.features.window_length_samples) +
                           " samples, filters, rate) differ from the configuration's");
  }
  return model;
}

void record_metadata(const TrainConfig& config, const TrainingResult& result, model::TrainingMetadata& meta) {
  const EpochReport& best = result.history[result.best_epoch - 1];
  meta.seed = config.options.seed;
  meta.epochs_run = result.history.size();
  meta.best_epoch = result.best_epoch;
  meta.train_loss = best.train_loss;
  meta.validation_loss = best.validation_loss;
  meta.created_utc = utc_now();
  meta.options = config.options;
}

}  // namespace

TrainedModel train_model(const TrainConfig& config, Dataset train, Dataset validation, const TrainingHooks& hooks) {
  TrainedModel trained{config.initial_model.empty() ? new_model(config, train) : fine_tuning_model(config), {}};
  model::Model& model = trained.model;
  model.model_id = config.model_id;
  model.scaling.normalize_in_place(train.targets);
  model.scaling.normalize_in_place(validation.targets);
  trained.result = Trainer(config.options).fit(model.network, train, validation, hooks.on_epoch, hooks.stop_requested);
  if (trained.result.best_epoch > 0) {
    record_metadata(config, trained.result, model.training);
  }
  return trained;
}

}  // namespace gaitdds::offline::training

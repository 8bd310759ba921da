#pragma once

#include <functional>

#include "gaitdds/core/model/model.hpp"
#include "gaitdds/offline/realtime_names.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/offline/training/train_config.hpp"
#include "gaitdds/offline/training/trainer.hpp"

namespace gaitdds::offline::training {

struct TrainingHooks {
  std::function<void(const EpochReport&)> on_epoch;
  std::function<bool()> stop_requested;  // checked before every batch
};

struct TrainedModel {
  model::Model model;     // the best epoch's weights, output scaling and training metadata
  TrainingResult result;  // best_epoch == 0: stopped before the first epoch ended; `model` is untrained
};

// The rules every training follows, whoever starts it:
// - from scratch: Glorot-uniform weights from options.seed; an estimator's
//   output scaling is fit to the training targets (the slope's σ divided by
//   √slope_loss_weight), a classifier's is the identity;
// - fine-tuning (config.initial_model set): that model's weights and output
//   scaling, so its weights mean what they meant; its kind and features must be
//   the configuration's (TrainConfigError naming the file otherwise);
// - both sets' targets are normalised by the model's output scaling;
// - the metadata records the seed, options, epochs run, the best epoch and its
//   losses, and the UTC time. The data paths are left to the caller, which
//   knows what they are relative to.
[[nodiscard]] TrainedModel train_model(const TrainConfig& config, Dataset train, Dataset validation,
                                       const TrainingHooks& hooks = {});

}  // namespace gaitdds::offline::training

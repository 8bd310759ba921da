#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "gaitdds/core/nn/mlp.hpp"
#include "gaitdds/offline/training/adam.hpp"
#include "gaitdds/offline/training/loss.hpp"
#include "gaitdds/offline/training/network_types.hpp"

namespace gaitdds::offline::training {

// Samples are columns. An empty mask (0 × 0) means every target is known.
struct Dataset {
  MatrixX<float> inputs;   // inputs × samples
  MatrixX<float> targets;  // outputs × samples
  MatrixX<float> mask;     // outputs × samples (1 known, 0 unknown), or empty

  [[nodiscard]] std::size_t samples() const { return static_cast<std::size_t>(inputs.cols()); }
  // Throws std::invalid_argument on inconsistent shapes or an empty set.
  void validate(std::size_t expected_inputs, std::size_t expected_outputs, const char* name) const;
};

struct EpochReport {
  std::size_t epoch = 0;         // 1-based
  double train_loss = 0.0;       // mean of the epoch's batch losses (dropout on), as Keras reports it
  double validation_loss = 0.0;  // NaN without a validation set (patience 0)
  std::size_t best_epoch = 0;
  double best_validation_loss = 0.0;
  double seconds = 0.0;
};

struct TrainingResult {
  std::vector<EpochReport> history;
  std::size_t best_epoch = 0;  // 0: no epoch completed
  double best_validation_loss = 0.0;
  bool early_stopped = false;  // patience ran out
  bool interrupted = false;    // stop_requested() said so
};

// Validation loss over a whole set, in chunks, without dropout.
[[nodiscard]] double evaluate_loss(const Mlp<float>& net, LossKind loss, const Dataset& data,
                                   std::size_t chunk_samples = 8192);

class Trainer {
 public:
  explicit Trainer(const TrainingOptions& options);

  // Trains `net` in place (it is not re-initialised) and leaves the weights of
  // the epoch with the lowest validation loss in it (with patience 0: of the
  // last finished epoch; `validation` may then be empty). `on_epoch` sees every
  // finished epoch; `stop_requested` is polled between batches (Ctrl-C).
  TrainingResult fit(Mlp<float>& net, const Dataset& train, const Dataset& validation,
                     const std::function<void(const EpochReport&)>& on_epoch = {},
                     const std::function<bool()>& stop_requested = {}) const;

 private:
  TrainingOptions options_;
};

}  // namespace gaitdds::offline::training

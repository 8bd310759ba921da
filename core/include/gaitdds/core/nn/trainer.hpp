#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "gaitdds/core/nn/adam.hpp"
#include "gaitdds/core/nn/loss.hpp"
#include "gaitdds/core/nn/mlp.hpp"

namespace gaitdds::core::nn {

// Samples are columns. An empty mask (0 × 0) means every target is known.
struct Dataset {
  MatrixX<float> inputs;   // inputs × samples
  MatrixX<float> targets;  // outputs × samples
  MatrixX<float> mask;     // outputs × samples (1 known, 0 unknown), or empty

  [[nodiscard]] std::size_t samples() const { return static_cast<std::size_t>(inputs.cols()); }
  // Throws std::invalid_argument on inconsistent shapes or an empty set.
  void validate(std::size_t expected_inputs, std::size_t expected_outputs, const char* name) const;
};

struct TrainingOptions {
  LossKind loss = LossKind::MaskedMeanSquaredError;
  std::size_t batch_size = 2048;
  std::size_t max_epochs = 500;
  std::size_t patience = 4;  // epochs without a better validation loss before stopping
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

struct EpochReport {
  std::size_t epoch = 0;    // 1-based
  double train_loss = 0.0;  // mean of the epoch's batch losses (dropout on), as Keras reports it
  double validation_loss = 0.0;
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
  // the epoch with the lowest validation loss in it. `on_epoch` sees every
  // finished epoch; `stop_requested` is polled between batches (Ctrl-C).
  TrainingResult fit(Mlp<float>& net, const Dataset& train, const Dataset& validation,
                     const std::function<void(const EpochReport&)>& on_epoch = {},
                     const std::function<bool()>& stop_requested = {}) const;

 private:
  TrainingOptions options_;
};

}  // namespace gaitdds::core::nn

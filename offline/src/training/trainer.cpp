#include "gaitdds/offline/training/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "gaitdds/offline/training/backprop.hpp"

namespace gaitdds::offline::training {

void Dataset::validate(std::size_t expected_inputs, std::size_t expected_outputs, const char* name) const {
  const std::string prefix = std::string(name) + " set: ";
  if (samples() == 0) {
    throw std::invalid_argument(prefix + "has no samples");
  }
  if (static_cast<std::size_t>(inputs.rows()) != expected_inputs) {
    throw std::invalid_argument(prefix + std::to_string(inputs.rows()) + " inputs per sample, network takes " +
                                std::to_string(expected_inputs));
  }
  if (static_cast<std::size_t>(targets.rows()) != expected_outputs || targets.cols() != inputs.cols()) {
    throw std::invalid_argument(prefix + "targets are " + std::to_string(targets.rows()) + " x " +
                                std::to_string(targets.cols()) + ", need " + std::to_string(expected_outputs) + " x " +
                                std::to_string(inputs.cols()));
  }
  if (mask.size() != 0 && (mask.rows() != targets.rows() || mask.cols() != targets.cols())) {
    throw std::invalid_argument(prefix + "mask shape differs from targets");
  }
  if (!inputs.allFinite() || !targets.allFinite()) {
    throw std::invalid_argument(prefix + "inputs or targets contain NaN/Inf (mask unknown targets instead)");
  }
}

double evaluate_loss(const Mlp<float>& net, LossKind loss, const Dataset& data, std::size_t chunk_samples) {
  LossAccumulator accumulator(loss, net.architecture().outputs());
  const auto total = static_cast<Eigen::Index>(data.samples());
  const auto chunk = static_cast<Eigen::Index>(chunk_samples);
  ForwardBuffers<float> buffers;
  for (Eigen::Index start = 0; start < total; start += chunk) {
    const Eigen::Index count = std::min(chunk, total - start);
    const MatrixX<float>& outputs = net.forward(data.inputs.middleCols(start, count), buffers);
    const MatrixX<float> no_mask;
    accumulator.add<float>(outputs, data.targets.middleCols(start, count),
                           data.mask.size() == 0
                               ? Eigen::Ref<const MatrixX<float>>(no_mask)
                               : Eigen::Ref<const MatrixX<float>>(data.mask.middleCols(start, count)));
  }
  return accumulator.value();
}

namespace {

void shuffle(std::vector<Eigen::Index>& order, Rng& rng) {
  for (std::size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[rng.below(i)]);
  }
}

void gather_columns(const MatrixX<float>& source, const std::vector<Eigen::Index>& order, std::size_t first,
                    std::size_t count, MatrixX<float>& batch) {
  batch.resize(source.rows(), static_cast<Eigen::Index>(count));
  for (std::size_t j = 0; j < count; ++j) {
    batch.col(static_cast<Eigen::Index>(j)) = source.col(order[first + j]);
  }
}

}  // namespace

Trainer::Trainer(const TrainingOptions& options) : options_(options) { options_.validate(); }

TrainingResult Trainer::fit(Mlp<float>& net, const Dataset& train, const Dataset& validation,
                            const std::function<void(const EpochReport&)>& on_epoch,
                            const std::function<bool()>& stop_requested) const {
  const Architecture& architecture = net.architecture();
  check_loss_fits_output(options_.loss, architecture.layers.back().activation);
  train.validate(architecture.inputs, architecture.outputs(), "training");
  const bool keeps_last_epoch = options_.patience == 0;
  const bool has_validation = !keeps_last_epoch || validation.samples() > 0;
  if (has_validation) {
    validation.validate(architecture.inputs, architecture.outputs(), "validation");
  }
  Eigen::setNbThreads(options_.threads);

  Rng rng(options_.seed);
  AdamOptimizer<float> optimizer(net, options_.adam);
  Backpropagation<float> backprop;
  std::vector<Eigen::Index> order(train.samples());
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  MatrixX<float> batch_inputs, batch_targets, batch_mask, output_gradient;

  TrainingResult result;
  Mlp<float> best = net;
  std::size_t epochs_without_improvement = 0;
  for (std::size_t epoch = 1; epoch <= options_.max_epochs; ++epoch) {
    const auto started = std::chrono::steady_clock::now();
    shuffle(order, rng);
    double loss_sum = 0.0;
    std::size_t batches = 0;
    for (std::size_t first = 0; first < order.size(); first += options_.batch_size) {
      if (stop_requested && stop_requested()) {
        result.interrupted = true;
        break;
      }
      const std::size_t count = std::min(options_.batch_size, order.size() - first);
      gather_columns(train.inputs, order, first, count, batch_inputs);
      gather_columns(train.targets, order, first, count, batch_targets);
      if (train.mask.size() != 0) {
        gather_columns(train.mask, order, first, count, batch_mask);
      }
      const MatrixX<float>& outputs = backprop.forward(net, batch_inputs, options_.dropout_rate, rng);
      loss_sum += loss_and_gradient<float>(options_.loss, architecture.layers.back().activation, outputs, batch_targets,
                                           batch_mask, output_gradient);
      optimizer.step(net, backprop.backward(net, batch_inputs, output_gradient));
      ++batches;
    }
    if (result.interrupted) {
      break;
    }

    EpochReport report;
    report.epoch = epoch;
    report.train_loss = loss_sum / static_cast<double>(batches);
    report.validation_loss =
        has_validation ? evaluate_loss(net, options_.loss, validation) : std::numeric_limits<double>::quiet_NaN();
    if (keeps_last_epoch || result.best_epoch == 0 || report.validation_loss < result.best_validation_loss) {
      result.best_epoch = epoch;
      result.best_validation_loss = report.validation_loss;
      best = net;
      epochs_without_improvement = 0;
    } else {
      ++epochs_without_improvement;
    }
    report.best_epoch = result.best_epoch;
    report.best_validation_loss = result.best_validation_loss;
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    result.history.push_back(report);
    if (on_epoch) {
      on_epoch(report);
    }
    if (!keeps_last_epoch && epochs_without_improvement >= options_.patience) {
      result.early_stopped = true;
      break;
    }
  }
  net = best;
  return result;
}

}  // namespace gaitdds::offline::training

// gaitdds side of the race against PyTorch (bench/pytorch_race/run.sh).
//   train_race write DIR [samples]   writes the shared data set from a simulated
//                                    walk: inputs.f32 (samples × 360, row-major)
//                                    and targets.f32 (samples × 3, standardised
//                                    per output), and a held-out tenth as
//                                    validation_inputs.f32 / validation_targets.f32
//   train_race run DIR EPOCHS THREADS trains the paper's estimator on it with
//                                    training::train_model() and prints one
//                                    JSON line of timings and losses per epoch
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "gaitdds/core/model/predictor.hpp"
#include "gaitdds/core/util/memory.hpp"
#include "gaitdds/offline/sim/gait_simulator.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/offline/training/train_model.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

void write_floats(const fs::path& path, const float* data, std::size_t count) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(count * sizeof(float)));
}

std::vector<float> read_floats(const fs::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    throw std::runtime_error(path.string() + ": cannot open (run 'train_race write' first)");
  }
  std::vector<float> values(static_cast<std::size_t>(in.tellg()) / sizeof(float));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(float)));
  return values;
}

// The first `samples` windows train, the next tenth validates; targets are
// standardised so that both frameworks fit the same numbers.
int write_dataset(const fs::path& dir, std::size_t samples) {
  using formats::ModeLabel;
  const std::size_t validation_samples = samples / 10;
  const double seconds_per_mode = static_cast<double>(samples + validation_samples + 200) / 200.0 / 3.0;
  sim::Scenario scenario;
  scenario.segments = {{ModeLabel::LevelWalking, seconds_per_mode, 30.0},
                       {ModeLabel::StairAscent, seconds_per_mode, 30.0},
                       {ModeLabel::StairDescent, seconds_per_mode, 30.0}};
  const formats::Recording recording = sim::GaitSimulator(scenario).simulate();
  const signal::FeatureConfig features;
  const signal::NormalizationStats stats = training::level_walking_normalization(recording, features, 0, 400);
  training::Dataset d = training::make_dataset(model::ModelKind::Estimator,
                                               {training::window_recording(recording, features, stats, 0)}, false);
  const auto train_n = std::min<Eigen::Index>(d.inputs.cols(), static_cast<Eigen::Index>(samples));
  const auto validation_n =
      std::min<Eigen::Index>(d.inputs.cols() - train_n, static_cast<Eigen::Index>(validation_samples));
  model::OutputScaling::fit(d.targets.leftCols(train_n), nn::MatrixX<float>()).normalize_in_place(d.targets);
  fs::create_directories(dir);
  const auto write_columns = [&](const std::string& prefix, Eigen::Index first, Eigen::Index n) {
    const nn::MatrixX<float> inputs = d.inputs.middleCols(first, n);
    const nn::MatrixX<float> targets = d.targets.middleCols(first, n);
    write_floats(dir / (prefix + "inputs.f32"), inputs.data(), static_cast<std::size_t>(inputs.size()));
    write_floats(dir / (prefix + "targets.f32"), targets.data(), static_cast<std::size_t>(targets.size()));
  };
  write_columns("", 0, train_n);
  write_columns("validation_", train_n, validation_n);
  std::printf("wrote %ld training and %ld validation samples of 360 inputs and 3 targets to %s\n",
              static_cast<long>(train_n), static_cast<long>(validation_n), dir.c_str());
  return 0;
}

training::Dataset read_dataset(const fs::path& dir, const std::string& prefix) {
  const std::vector<float> inputs = read_floats(dir / (prefix + "inputs.f32"));
  const std::vector<float> targets = read_floats(dir / (prefix + "targets.f32"));
  const auto n = static_cast<Eigen::Index>(targets.size() / 3);
  training::Dataset d;
  d.inputs = Eigen::Map<const nn::MatrixX<float>>(inputs.data(), 360, n);
  d.targets = Eigen::Map<const nn::MatrixX<float>>(targets.data(), 3, n);
  return d;
}

model::Model paper_classifier() {
  model::Model m;
  m.kind = model::ModelKind::Classifier;
  m.network = nn::Mlp<float>(nn::Architecture::classifier());
  m.network.initialize_glorot_uniform(1);
  m.output_names = {"a", "b", "c"};
  m.scaling = model::OutputScaling::identity(3);
  return m;
}

std::string json_list(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    char number[32];
    std::snprintf(number, sizeof number, "%s%.5f", i ? ", " : "", values[i]);
    text += number;
  }
  return text + "]";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int run(const fs::path& dir, std::size_t epochs, int threads) {
  const training::Dataset train = read_dataset(dir, "");
  const training::Dataset validation = read_dataset(dir, "validation_");
  const Eigen::Index n = train.inputs.cols();

  training::TrainConfig config;
  config.model_id = "race";
  config.options.max_epochs = epochs;
  config.options.patience = epochs;
  config.options.threads = threads;
  config.options.seed = 1;
  std::vector<double> epoch_s, train_loss, validation_loss;
  training::TrainingHooks hooks;
  hooks.on_epoch = [&](const training::EpochReport& r) {
    epoch_s.push_back(r.seconds);
    train_loss.push_back(r.train_loss);
    validation_loss.push_back(r.validation_loss);
  };
  const model::Model estimator = training::train_model(config, train, validation, hooks).model;

  const model::Model classifier = paper_classifier();
  Eigen::setNbThreads(threads);
  const Eigen::Index batch_samples = std::min<Eigen::Index>(n, 65536);
  model::BatchPredictor estimate_batch(estimator);
  model::BatchPredictor classify_batch(classifier);
  std::vector<double> batch_rates;
  for (int repeat = 0; repeat < 5; ++repeat) {
    const auto start = Clock::now();
    for (Eigen::Index first = 0; first < batch_samples; first += 8192) {
      const Eigen::Index count = std::min<Eigen::Index>(8192, batch_samples - first);
      const auto block = train.inputs.middleCols(first, count);
      volatile float sink =
          model::predict_batch(estimator, block)(0, 0) + model::predict_batch(classifier, block)(0, 0);
      (void)sink;
    }
    batch_rates.push_back(static_cast<double>(batch_samples) /
                          std::chrono::duration<double>(Clock::now() - start).count());
  }

  model::SingleSamplePredictor estimate_one(estimator);
  model::SingleSamplePredictor classify_one(classifier);
  std::vector<double> single_us;
  for (Eigen::Index i = 0; i < 20000; ++i) {
    const std::span<const float> window(train.inputs.col(i % 64).data(), 360);  // hot, as in a service
    const auto start = Clock::now();
    volatile float sink = estimate_one.predict(window)[0] + classify_one.predict(window)[0];
    (void)sink;
    single_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  std::printf(
      "{\"framework\": \"gaitdds\", \"samples\": %ld, \"threads\": %d, \"epoch_s\": %.4f, \"batch_samples_per_s\": "
      "%.0f, \"single_sample_us\": %.3f, \"epoch_seconds\": %s, \"epoch_mean_train_loss\": %s, "
      "\"validation_loss\": %s}\n",
      static_cast<long>(n), threads, median(epoch_s), median(batch_rates), median(single_us),
      json_list(epoch_s).c_str(), json_list(train_loss).c_str(), json_list(validation_loss).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  util::keep_freed_memory_for_reuse();
  try {
    const std::string command = argc > 2 ? argv[1] : "";
    if (command == "write") {
      return write_dataset(argv[2], argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 400000);
    }
    if (command == "run" && argc > 4) {
      return run(argv[2], std::strtoul(argv[3], nullptr, 10), std::atoi(argv[4]));
    }
    std::fprintf(stderr, "usage: train_race write DIR [samples] | train_race run DIR EPOCHS THREADS\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train_race: %s\n", e.what());
    return 1;
  }
}

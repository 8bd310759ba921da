// gaitdds side of the race against PyTorch (bench/pytorch_race/run.sh).
//   train_race write DIR [samples]   writes the shared data set: inputs.f32
//                                    (samples × 360, row-major), targets.f32
//                                    (samples × 3) from a simulated walk
//   train_race run DIR EPOCHS THREADS trains the paper's estimator on it and
//                                    prints one JSON line of timings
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

int write_dataset(const fs::path& dir, std::size_t samples) {
  using formats::ModeLabel;
  const double seconds_per_mode = static_cast<double>(samples + 200) / 200.0 / 3.0;
  sim::Scenario scenario;
  scenario.segments = {{ModeLabel::LevelWalking, seconds_per_mode, 30.0},
                       {ModeLabel::StairAscent, seconds_per_mode, 30.0},
                       {ModeLabel::StairDescent, seconds_per_mode, 30.0}};
  const formats::Recording recording = sim::GaitSimulator(scenario).simulate();
  const signal::FeatureConfig features;
  const signal::NormalizationStats stats = training::level_walking_normalization(recording, features, 0, 400);
  const training::Dataset d = training::make_dataset(
      model::ModelKind::Estimator, {training::window_recording(recording, features, stats, 0)}, false);
  const auto n = std::min<Eigen::Index>(d.inputs.cols(), static_cast<Eigen::Index>(samples));
  fs::create_directories(dir);
  write_floats(dir / "inputs.f32", d.inputs.data(), static_cast<std::size_t>(n * d.inputs.rows()));
  write_floats(dir / "targets.f32", d.targets.data(), static_cast<std::size_t>(n * d.targets.rows()));
  std::printf("wrote %ld samples of 360 inputs and 3 targets to %s\n", static_cast<long>(n), dir.c_str());
  return 0;
}

model::Model paper_model(model::ModelKind kind) {
  model::Model m;
  m.kind = kind;
  m.network = nn::Mlp<float>(kind == model::ModelKind::Estimator ? nn::Architecture::estimator()
                                                                 : nn::Architecture::classifier());
  m.network.initialize_glorot_uniform(1);
  m.output_names = {"a", "b", "c"};
  m.scaling = model::OutputScaling::identity(3);
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int run(const fs::path& dir, std::size_t epochs, int threads) {
  const std::vector<float> inputs = read_floats(dir / "inputs.f32");
  const std::vector<float> targets = read_floats(dir / "targets.f32");
  const auto n = static_cast<Eigen::Index>(targets.size() / 3);
  training::Dataset train;
  train.inputs = Eigen::Map<const nn::MatrixX<float>>(inputs.data(), 360, n);
  train.targets = Eigen::Map<const nn::MatrixX<float>>(targets.data(), 3, n);
  training::Dataset validation;
  validation.inputs = train.inputs.leftCols(2048);
  validation.targets = train.targets.leftCols(2048);

  model::Model estimator = paper_model(model::ModelKind::Estimator);
  nn::TrainingOptions options = nn::TrainingOptions::paper_estimator();
  options.max_epochs = epochs;
  options.patience = epochs;
  options.threads = threads;
  const training::TrainingResult result = training::Trainer(options).fit(estimator.network, train, validation);
  std::vector<double> epoch_s;
  for (const auto& r : result.history) {
    epoch_s.push_back(r.seconds);
  }

  const model::Model classifier = paper_model(model::ModelKind::Classifier);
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
      "%.0f, \"single_sample_us\": %.3f, \"final_train_loss\": %.5f}\n",
      static_cast<long>(n), threads, median(epoch_s), median(batch_rates), median(single_us),
      result.history.back().train_loss);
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

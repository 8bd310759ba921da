// Per-sample cost of what the estimator and classifier services do for every
// IMU sample: the preprocessing step and both networks (paper sizes, random
// weights: speed does not depend on the values). Besides Google Benchmark's
// mean time, each benchmark times every single call and reports the median
// and the 99th percentile in µs as counters. With --estimator-model=FILE and
// --classifier-model=FILE it also times those trained networks, each behind
// its own preprocessing as in its service (BM_FeaturesAndModelFilesPerSample).
#include <benchmark/benchmark.h>

#include "bench_data.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/model/predictor.hpp"
#include "gaitdds/core/signal/preprocessor.hpp"
#include "gaitdds/core/util/memory.hpp"

namespace {

using namespace gaitdds::core;
using Clock = std::chrono::steady_clock;

model::Model paper_model(model::ModelKind kind, std::size_t window_length) {
  model::Model m;
  m.kind = kind;
  m.features.window_length_samples = window_length;
  const std::size_t inputs = m.features.network_input_size();
  m.network = nn::Mlp<float>(kind == model::ModelKind::Estimator ? nn::Architecture::estimator(inputs)
                                                                 : nn::Architecture::classifier(inputs));
  m.network.initialize_glorot_uniform(1);
  m.output_names = {"a", "b", "c"};
  m.scaling = model::OutputScaling::identity(3);
  return m;
}

using gaitdds::bench::random_signal;
using gaitdds::bench::typical_stats;

// Runs `per_sample` on 4096 samples per benchmark iteration, timing each call.
template <typename PerSample>
void run_timed(benchmark::State& state, PerSample per_sample) {
  constexpr std::int64_t kSamples = 4096;
  std::vector<double> call_us;
  call_us.reserve(static_cast<std::size_t>(kSamples) * 64);
  for (auto _ : state) {
    for (std::int64_t n = 0; n < kSamples; ++n) {
      const auto start = Clock::now();
      per_sample(static_cast<std::size_t>(n));
      call_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    }
  }
  std::sort(call_us.begin(), call_us.end());
  state.SetItemsProcessed(state.iterations() * kSamples);
  state.counters["median_us"] = call_us[call_us.size() / 2];
  state.counters["p99_us"] = call_us[call_us.size() * 99 / 100];
}

void BM_FeaturesAndBothNetworksPerSample(benchmark::State& state) {
  const auto samples = random_signal(4096);
  signal::Preprocessor preprocessor(signal::FeatureConfig{}, typical_stats());
  model::SingleSamplePredictor estimator(paper_model(model::ModelKind::Estimator, 60));
  model::SingleSamplePredictor classifier(paper_model(model::ModelKind::Classifier, 60));
  std::vector<float> window(preprocessor.window().flattened_size());
  run_timed(state, [&](std::size_t n) {
    (void)preprocessor.step(samples[n]);
    preprocessor.window().copy_flattened(window);
    benchmark::DoNotOptimize(estimator.predict(window).data());
    benchmark::DoNotOptimize(classifier.predict(window).data());
  });
}
BENCHMARK(BM_FeaturesAndBothNetworksPerSample)->Unit(benchmark::kMicrosecond);

// What the two services do per sample with these models: each its own
// preprocessing (their windows may differ) and its network.
void features_and_model_files(benchmark::State& state, const model::Model& estimator_model,
                              const model::Model& classifier_model) {
  const auto samples = random_signal(4096);
  signal::Preprocessor estimator_features(estimator_model.features, typical_stats());
  signal::Preprocessor classifier_features(classifier_model.features, typical_stats());
  model::SingleSamplePredictor estimator(estimator_model);
  model::SingleSamplePredictor classifier(classifier_model);
  std::vector<float> estimator_window(estimator_features.window().flattened_size());
  std::vector<float> classifier_window(classifier_features.window().flattened_size());
  run_timed(state, [&](std::size_t n) {
    (void)estimator_features.step(samples[n]);
    estimator_features.window().copy_flattened(estimator_window);
    benchmark::DoNotOptimize(estimator.predict(estimator_window).data());
    (void)classifier_features.step(samples[n]);
    classifier_features.window().copy_flattened(classifier_window);
    benchmark::DoNotOptimize(classifier.predict(classifier_window).data());
  });
}

template <model::ModelKind Kind, std::size_t Window>
void BM_NetworkPerSample(benchmark::State& state) {
  model::SingleSamplePredictor predictor(paper_model(Kind, Window));
  std::vector<float> window(predictor.input_size(), 0.5F);
  run_timed(state, [&](std::size_t n) {
    window[n % window.size()] = static_cast<float>(n % 7);
    benchmark::DoNotOptimize(predictor.predict(window).data());
  });
}
BENCHMARK(BM_NetworkPerSample<model::ModelKind::Estimator, 60>)
    ->Name("BM_EstimatorPerSample")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NetworkPerSample<model::ModelKind::Classifier, 60>)
    ->Name("BM_ClassifierPerSample")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NetworkPerSample<model::ModelKind::Classifier, 1>)
    ->Name("BM_BaselinePerSample")
    ->Unit(benchmark::kMicrosecond);

void BM_BothNetworksBatched(benchmark::State& state) {
  const model::Model estimator = paper_model(model::ModelKind::Estimator, 60);
  const model::Model classifier = paper_model(model::ModelKind::Classifier, 60);
  const nn::MatrixX<float> inputs = nn::MatrixX<float>::Random(360, state.range(0));
  Eigen::setNbThreads(1);
  model::BatchPredictor estimate(estimator);
  model::BatchPredictor classify(classifier);
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimate.predict(inputs).data());
    benchmark::DoNotOptimize(classify.predict(inputs).data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_BothNetworksBatched)->Arg(8192)->Unit(benchmark::kMillisecond);

// Takes --NAME=VALUE out of argv (Google Benchmark refuses flags it does not know).
std::string take_flag(int& argc, char** argv, std::string_view name) {
  const std::string prefix = "--" + std::string(name) + "=";
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.substr(0, prefix.size()) == prefix) {
      std::string value(arg.substr(prefix.size()));
      std::copy(argv + i + 1, argv + argc, argv + i);
      --argc;
      return value;
    }
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  gaitdds::core::util::keep_freed_memory_for_reuse();  // as the tools and services do
  const std::string estimator_path = take_flag(argc, argv, "estimator-model");
  const std::string classifier_path = take_flag(argc, argv, "classifier-model");
  if (estimator_path.empty() != classifier_path.empty()) {
    std::fprintf(stderr, "bench_inference: give both --estimator-model and --classifier-model, or neither\n");
    return 2;
  }
  if (!estimator_path.empty()) {
    try {
      const model::Model estimator = model::load_model(estimator_path);
      const model::Model classifier = model::load_model(classifier_path);
      benchmark::RegisterBenchmark("BM_FeaturesAndModelFilesPerSample", [estimator,
                                                                         classifier](benchmark::State& state) {
        features_and_model_files(state, estimator, classifier);
      })->Unit(benchmark::kMicrosecond);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_inference: %s\n", e.what());
      return 2;
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// Cost of the streaming input path of both networks, per sample: one
// Preprocessor::step (filters, pseudo-integrators, normalisation, window push)
// plus copying the 360-float window out, as a service does before inference.
#include <benchmark/benchmark.h>

#include "bench_data.hpp"

#include <random>
#include <vector>

#include "gaitdds/core/signal/preprocessor.hpp"

namespace {

using namespace gaitdds::core;

using gaitdds::bench::random_signal;
using gaitdds::bench::typical_stats;

void BM_StreamingFeaturesPerSample(benchmark::State& state) {
  const auto samples = random_signal(4096);
  signal::Preprocessor preprocessor(signal::FeatureConfig{}, typical_stats());
  std::vector<float> window(preprocessor.window().flattened_size());
  std::size_t n = 0;
  for (auto _ : state) {
    const signal::PreprocessStatus status = preprocessor.step(samples[n++ & 4095U]);
    benchmark::DoNotOptimize(status);
    preprocessor.window().copy_flattened(window);
    benchmark::DoNotOptimize(window.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StreamingFeaturesPerSample);

void BM_BatchWindowsPerSample(benchmark::State& state) {
  const auto samples = random_signal(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    const signal::WindowBatch batch = signal::build_windows(signal::FeatureConfig{}, typical_stats(), samples);
    benchmark::DoNotOptimize(batch.inputs.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_BatchWindowsPerSample)->Arg(100'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

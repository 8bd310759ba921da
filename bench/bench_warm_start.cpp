// What the warm start after a restart or a cut link costs (docs/reliability.md):
// the bridge keeping every published gait/imu sample for gait/imu_history,
// and an estimator replaying a history through its filters when it arrives.
#include <benchmark/benchmark.h>

#include <gaitdds/msg/gaitdds.h>

#include <vector>

#include "bench_data.hpp"
#include "gaitdds/core/online/device_pipeline.hpp"
#include "gaitdds/sensor_bridge/imu_history_store.hpp"

namespace {

using namespace gaitdds;

// On the bridge's link thread, after every publish.
void BM_BridgeKeepsASample(benchmark::State& state) {
  sensor_bridge::ImuHistoryStore store({"left_shank", "right_shank"}, 800);
  msg::ImuSample sample;
  sample.device_id("right_shank");
  std::uint32_t seq = 0;
  for (auto _ : state) {
    sample.seq(seq++);
    store.keep(sample);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BridgeKeepsASample);

// On the bridge's request listener: copying a device's history out.
void BM_BridgeCopiesAHistory(benchmark::State& state) {
  const auto samples = static_cast<std::size_t>(state.range(0));
  sensor_bridge::ImuHistoryStore store({"right_shank"}, samples);
  msg::ImuSample sample;
  sample.device_id("right_shank");
  for (std::uint32_t seq = 0; seq < samples; ++seq) {
    sample.seq(seq);
    store.keep(sample);
  }
  for (auto _ : state) {
    const msg::ImuHistory history = store.history_of("right_shank");
    benchmark::DoNotOptimize(history.samples().data());
  }
}
BENCHMARK(BM_BridgeCopiesAHistory)->Arg(800)->Arg(4000)->Unit(benchmark::kMicrosecond);

// In the estimator or classifier, once per restart: a history replayed.
void BM_PipelineReplaysAHistory(benchmark::State& state) {
  const auto samples = static_cast<std::uint32_t>(state.range(0));
  const auto signal = bench::random_signal(samples + 1);
  std::vector<core::online::DeviceInput> history;
  for (std::uint32_t seq = 0; seq < samples; ++seq) {
    history.push_back({seq, signal[seq], false});
  }
  for (auto _ : state) {
    state.PauseTiming();
    core::online::DevicePipeline pipeline{core::online::DevicePipelineConfig{}};
    pipeline.set_calibration(bench::typical_stats());
    pipeline.step({samples - 1, signal[samples - 1], false});
    state.ResumeTiming();
    benchmark::DoNotOptimize(pipeline.warm_start(history));
  }
}
BENCHMARK(BM_PipelineReplaysAHistory)->Arg(800)->Arg(4000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

// What authenticating the MCU link costs per frame: encoding and decoding an
// estimate frame as protocol version 1 and as version 2 (HMAC-SHA-256).
#include <benchmark/benchmark.h>

#include "gaitdds/mcu_link/documented_examples.hpp"
#include "gaitdds/mcu_link/frame_codec.hpp"

namespace {

using namespace gaitdds::mcu_link;

void BM_EncodeEstimate(benchmark::State& state) {
  const bool authenticated = state.range(0) != 0;
  FrameEncoder encoder = authenticated ? FrameEncoder(documented::key(), 1) : FrameEncoder();
  const EstimateMessage message = documented::estimate();
  for (auto _ : state) {
    benchmark::DoNotOptimize(encoder.encode(message));
  }
  state.SetLabel(authenticated ? "version 2 (HMAC-SHA-256)" : "version 1");
}
BENCHMARK(BM_EncodeEstimate)->Arg(0)->Arg(1);

void BM_DecodeEstimate(benchmark::State& state) {
  const bool authenticated = state.range(0) != 0;
  FrameEncoder encoder = authenticated ? FrameEncoder(documented::key(), 1) : FrameEncoder();
  std::vector<std::vector<std::uint8_t>> frames;
  for (int i = 0; i < 4096; ++i) {
    frames.push_back(encoder.encode(documented::estimate()));
  }
  std::size_t decoded = 0;
  std::size_t next = 0;
  auto decoder = std::make_unique<FrameDecoder>([&decoded](const Message&) { ++decoded; },
                                                authenticated ? std::optional(documented::key()) : std::nullopt);
  for (auto _ : state) {
    if (next == frames.size()) {  // counters must keep growing: start a new receiver
      state.PauseTiming();
      decoder = std::make_unique<FrameDecoder>([&decoded](const Message&) { ++decoded; },
                                               authenticated ? std::optional(documented::key()) : std::nullopt);
      next = 0;
      state.ResumeTiming();
    }
    decoder->feed(frames[next++]);
  }
  if (decoded != static_cast<std::size_t>(state.iterations())) {
    state.SkipWithError("a frame was not decoded");
  }
  state.SetLabel(authenticated ? "version 2 (HMAC-SHA-256)" : "version 1");
}
BENCHMARK(BM_DecodeEstimate)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();

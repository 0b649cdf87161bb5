// Sampling a 256-row batch from a replay buffer of LaGEA's row layout (obs 39, action 4, two
// 1024-float frame embeddings, a 768-float feedback embedding: ~11.5 KB a row), filled to
// `rows`: whether a long run's gigabyte buffer makes the sample dearer (2026-12-22, quiet: 222 us
// from 10k rows, 244 us from 500k, so barely).
//   build/bench/replay_bench [--benchmark_filter=Sample/500000]
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.h"
#include "learn/replay_buffer.h"

namespace {

using lagea::learn::ReplayBuffer;

void BM_Sample(benchmark::State& state) {
  const int64_t rows = state.range(0);
  lagea::learn::ReplayLayout layout{
      .obs_dim = 39, .action_dim = 4, .frame_dim = 1024, .feedback_dim = 768};
  ReplayBuffer buffer(layout, rows);
  std::vector<float> obs(39, 0.5f), action(4, 0.1f), frame(1024, 0.25f);
  for (int64_t i = 0; i < rows; ++i) {
    buffer.add({.obs = obs,
                .action = action,
                .next_obs = obs,
                .episode = i / 500,
                .step = int(i % 500),
                .frame_before = frame,
                .frame_after = frame});
  }
  lagea::learn::Batch batch(layout, 256);
  lagea::Rng rng(1);
  for (auto _ : state) {
    buffer.sample(rng, batch);
    benchmark::DoNotOptimize(batch.frame_after.data());
  }
  // obs and next_obs, action, both frames, feedback, and six scalars (reward ... step)
  const int row_floats =
      2 * layout.obs_dim + layout.action_dim + 2 * layout.frame_dim + layout.feedback_dim + 6;
  state.counters["MB/batch"] = 256.0 * row_floats * sizeof(float) / 1e6;
}
BENCHMARK(BM_Sample)->Arg(10000)->Arg(500000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

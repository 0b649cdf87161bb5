// Per-frame cost of the weightless image encoders and of the fitted encoder's network (as
// `lagea fit-encoder` writes it; untrained weights cost the same), batched, at the training
// resolutions (84 and 128 px) on synthetic frames, and of the hash text encoder per sentence. Run:
//   build/bench/encoders_bench --benchmark_counters_tabular=true
// Time is wall time and CPU is the whole process's (all threads); on a shared machine CPU/frame
// is the honest cost. frames/s is per wall second. Threads: LAGEA_THREADS (default 1: in
// training the renderer and simulator hold the other core; 2 threads spin when it is busy).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "core/rng.h"
#include "encoders/fitted_network.h"
#include "encoders/image_encoder.h"
#include "encoders/text_encoder.h"
#include "encoders/threads.h"

namespace {

using namespace lagea::encoders;

constexpr int kBatch = 64;  // frames per encode call, as a 64-frame episode chunk

// Noise frames with a few flat rectangles, so histograms and edges are not degenerate.
std::vector<lagea::render::Image> frames(int size, int count) {
  lagea::Rng rng(7);
  std::vector<lagea::render::Image> out(count);
  for (auto& f : out) {
    f = {size, size, std::vector<uint8_t>(static_cast<size_t>(size) * size * 3)};
    for (auto& v : f.rgb) v = static_cast<uint8_t>(rng.integer(0, 255));
  }
  return out;
}

void BM_ImageEncoder(benchmark::State& state, const ImageEncoderConfig& config) {
  const int size = static_cast<int>(state.range(0));
  // each backend resizes the frame to its own input size
  auto encoder = make_image_encoder(config);
  const auto batch = frames(size, kBatch);
  for (auto _ : state) benchmark::DoNotOptimize(encoder->encode(batch));
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kBatch,
                                                  benchmark::Counter::kIsRate);
  state.counters["dim"] = encoder->dim();
}

void BM_HashText(benchmark::State& state) {
  auto encoder = make_text_encoder({});
  std::vector<std::string> texts(kBatch,
                                 "The gripper closed before reaching the puck, so it "
                                 "pushed the puck away from the target.");
  for (auto _ : state) benchmark::DoNotOptimize(encoder->embed(texts));
  state.counters["texts/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kBatch,
                                                 benchmark::Counter::kIsRate);
}

const bool registered = [] {
  const char* env = std::getenv("LAGEA_THREADS");
  set_torch_threads(env ? std::atoi(env) : 1);
  // the fitted encoder's network at its default size, loaded as torchscript:FILE
  const auto fitted = std::filesystem::temp_directory_path() / "encoders_bench_fitted.pt";
  make_fitted_network(FittedNetworkConfig{}, 84, 1).save(fitted.string());
  ImageEncoderConfig fitted_config{.spec = "torchscript:" + fitted.string()};
  fitted_config.torchscript.preprocess = {.crop = "none", .size = 84, .normalise = "clip"};
  const std::pair<const char*, ImageEncoderConfig> encoders[] = {
      {"pixels", {.spec = "pixels"}},
      {"randconv", {.spec = "randconv"}},
      {"histogram", {.spec = "histogram"}},
      {"fitted", fitted_config}};
  for (const auto& [name, config] : encoders) {
    benchmark::RegisterBenchmark(name, BM_ImageEncoder, config)
        ->Arg(84)
        ->Arg(128)
        ->MeasureProcessCPUTime()
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("hash_text", BM_HashText)
      ->MeasureProcessCPUTime()
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();

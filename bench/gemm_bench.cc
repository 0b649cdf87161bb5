// The GEMM rate the learners get: learn::mlp's forward of one layer (oneDNN sgemm plus the bias
// copy) at the loop's shapes, 256 rows by 256 x 256 (SAC's hidden layers) and 256 x 768 (the image
// head on 16 px frames), on 1 thread, in GMAC/s; and the same with bfloat16 operands
// (BM_LinearBf16, the opt-in sac.bf16_gemm). scripts/throughput.sh divides each method's measured
// multiply-adds per env step by this rate to state the loop's arithmetic floor.
//   build/bench/gemm_bench [--benchmark_format=json]
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include "learn/mlp.h"
#include "learn/sac.h"

namespace {

void linear(benchmark::State& state, lagea::learn::GemmPrecision precision) {
  lagea::learn::set_torch_threads(1);
  const int64_t rows = 256, in = state.range(0), out = 256;
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(1);
  torch::NoGradGuard no_grad;
  at::Tensor x = torch::randn({rows, in}, gen), w = torch::randn({out, in}, gen);
  at::Tensor b = torch::randn({out}, gen);
  for (auto _ : state) benchmark::DoNotOptimize(lagea::learn::mlp(x, {w, b}, precision));
  state.counters["GMAC/s"] = benchmark::Counter(
      double(rows * in * out) * 1e-9 * double(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_Linear(benchmark::State& state) { linear(state, lagea::learn::GemmPrecision::fp32); }
BENCHMARK(BM_Linear)->Arg(256)->Arg(768)->MinTime(0.5);

// sac.bf16_gemm's layer: the operands rounded to bfloat16 (their conversion timed too)
void BM_LinearBf16(benchmark::State& state) { linear(state, lagea::learn::GemmPrecision::bf16); }
BENCHMARK(BM_LinearBf16)->Arg(256)->Arg(768)->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();

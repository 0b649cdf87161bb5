// Environment throughput per task (no rendering) against raw mj_step on the same model and
// state, and training-frame time at 84 and 128 px. Run:
//   build/bench/env_bench --benchmark_counters_tabular=true
// env_steps/s counts env steps (5 mj_step each). The raw loop replays the same actions from the
// same state with only the mocap/ctrl writes and mj_step, so ratio = raw time / env time is the
// environment's overhead (goal >= 0.9). Times are this thread's CPU time: the machine is shared.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <array>

#include "env/environment.h"
#include "tasks/metaworld/common.h"
#include "tasks/registry.h"

namespace {

using lagea::env::Environment;

constexpr int kBlock = 100;  // env steps per timed block

double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// What Environment::step does to the simulation, and nothing else.
void raw_env_step(const mjModel* model, mjData* data, int mocap, const std::array<float, 4>& a,
                  int substeps) {
  namespace mw = lagea::tasks::mw;
  for (int i = 0; i < 3; ++i) {
    double& p = data->mocap_pos[3 * mocap + i];
    p = std::clamp(p + a[i] / 100.0, mw::kHandLow[i], mw::kHandHigh[i]);
  }
  data->ctrl[0] = a[3];
  data->ctrl[1] = -a[3];
  for (int i = 0; i < substeps; ++i) mj_step(model, data);
}

void BM_EnvStepVsRaw(benchmark::State& state, const std::string& task) {
  Environment env({.task = task, .seed = 0});
  env.reset(0);
  lagea::Rng rng(1);
  const mjModel* model = env.physics().model();
  lagea::sim::DataPtr raw = lagea::sim::make_data(model);
  const int mocap = model->body_mocapid[mj_name2id(model, mjOBJ_BODY, "mocap")];
  double env_time = 0, raw_time = 0;
  int64_t steps = 0;
  std::vector<std::array<float, 4>> actions(kBlock);
  for (auto _ : state) {
    if (steps > 0 && steps % env.horizon() == 0) env.reset();
    for (auto& a : actions) {
      for (auto& x : a) x = static_cast<float>(rng.uniform(-0.3, 0.3));
    }
    mj_copyData(raw.get(), model, env.physics().data());
    double start = thread_seconds();
    for (const auto& a : actions) env.step(a);
    env_time += thread_seconds() - start;
    start = thread_seconds();
    for (const auto& a : actions) raw_env_step(model, raw.get(), mocap, a, env.substeps());
    raw_time += thread_seconds() - start;
    steps += kBlock;
  }
  state.counters["env_steps/s"] = steps / env_time;
  state.counters["raw_steps/s"] = steps / raw_time;
  state.counters["ratio"] = raw_time / env_time;
}

void BM_Frame(benchmark::State& state, const std::string& task) {
  Environment env({.task = task, .seed = 0});
  env.reset(0);
  const int size = static_cast<int>(state.range(0));
  env.render("corner2", size, size);  // context creation outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(env.render("corner2", size, size));
}

const bool registered = [] {
  for (const auto& task : lagea::tasks::task_names()) {
    benchmark::RegisterBenchmark(("EnvStepVsRaw/" + task).c_str(), BM_EnvStepVsRaw, task)
        ->MinTime(1.0)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Frame/" + task).c_str(), BM_Frame, task)
        ->Arg(84)
        ->Arg(128)
        ->UseRealTime()  // the rasteriser works in other threads: wall time per frame
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();

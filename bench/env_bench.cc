// Environment throughput per task (no rendering) against raw mj_step on the same model and
// state, and training-frame time at 84 and 128 px from the family's default camera. Run:
//   build/bench/env_bench --benchmark_counters_tabular=true
// env_steps/s counts env steps (Meta-World 5 mj_step each, Fetch 20). The raw loop replays the
// same actions from the same state with only the family's mocap/ctrl/finger writes and mj_step, so
// ratio = raw time / env time is the environment's overhead (goal >= 0.9). Times are this
// thread's CPU time: the machine is shared.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <array>

#include "env/environment.h"
#include "render/gl_context.h"
#include "tasks/fetch/common.h"
#include "tasks/metaworld/common.h"
#include "tasks/registry.h"

namespace {

using lagea::env::Environment;

constexpr int kBlock = 100;  // env steps per timed block (at most an episode: Fetch's is 50)

double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// What Environment::step does to the simulation, and nothing else.
// Meta-World: the mocap moves by 1 cm per action unit, clipped to the hand's box; gripper ctrl.
void raw_metaworld_step(const mjModel* model, mjData* data, const std::array<float, 4>& a,
                        int substeps) {
  namespace mw = lagea::tasks::mw;
  const int mocap = model->body_mocapid[mj_name2id(model, mjOBJ_BODY, "mocap")];
  for (int i = 0; i < 3; ++i) {
    double& p = data->mocap_pos[3 * mocap + i];
    p = std::clamp(p + a[i] / 100.0, mw::kHandLow[i], mw::kHandHigh[i]);
  }
  data->ctrl[0] = a[3];
  data->ctrl[1] = -a[3];
  for (int i = 0; i < substeps; ++i) mj_step(model, data);
}

// Fetch: the mocap at the gripper plus 5 cm per action unit, its quaternion pulled down, and the
// fingers: PickAndPlace's actuators at their joint's position plus a[3], the other tasks' blocked
// fingers (no actuators) held shut after the step.
void raw_fetch_step(const mjModel* model, mjData* data, const std::array<float, 4>& a,
                    int substeps) {
  const int gripper = mj_name2id(model, mjOBJ_BODY, "robot0:gripper_link");
  const int mocap = model->body_mocapid[mj_name2id(model, mjOBJ_BODY, "robot0:mocap")];
  for (int i = 0; i < 3; ++i) {
    data->mocap_pos[3 * mocap + i] =
        data->xpos[3 * gripper + i] + lagea::tasks::fetch::kActionScale * a[i];
  }
  double* q = data->mocap_quat + 4 * mocap;
  for (int i = 0; i < 4; ++i) q[i] = data->xquat[4 * gripper + i] + (i % 2 == 0 ? 1.0 : 0.0);
  mju_normalize4(q);
  for (int k = 0; k < model->nu; ++k)
    data->ctrl[k] = data->qpos[model->jnt_qposadr[model->actuator_trnid[2 * k]]] + a[3];
  for (int i = 0; i < substeps; ++i) mj_step(model, data);
  if (model->nu > 0) return;
  for (const char* finger : {"robot0:r_gripper_finger_joint", "robot0:l_gripper_finger_joint"})
    data->qpos[model->jnt_qposadr[mj_name2id(model, mjOBJ_JOINT, finger)]] = 0;
}

void BM_EnvStepVsRaw(benchmark::State& state, const std::string& task) {
  Environment env({.task = task, .seed = 0});
  env.reset(0);
  lagea::Rng rng(1);
  const mjModel* model = env.physics().model();
  lagea::sim::DataPtr raw = lagea::sim::make_data(model);
  const auto raw_step = env.family().name == "fetch" ? raw_fetch_step : raw_metaworld_step;
  double env_time = 0, raw_time = 0;
  int64_t steps = 0;
  const int block = std::min(kBlock, env.horizon());
  std::vector<std::array<float, 4>> actions(block);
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
    for (const auto& a : actions) raw_step(model, raw.get(), a, env.substeps());
    raw_time += thread_seconds() - start;
    steps += block;
  }
  state.counters["env_steps/s"] = steps / env_time;
  state.counters["raw_steps/s"] = steps / raw_time;
  state.counters["ratio"] = raw_time / env_time;
}

void BM_Frame(benchmark::State& state, const std::string& task) {
  Environment env({.task = task, .seed = 0});
  env.reset(0);
  const int size = static_cast<int>(state.range(0));
  env.render("", size, size);  // context creation outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(env.render("", size, size));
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

int main(int argc, char** argv) {
  lagea::render::rasterize_on_calling_thread();  // as the lagea CLI renders
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

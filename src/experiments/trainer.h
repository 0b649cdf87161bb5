// The training loop every method shares (docs/architecture.md shows one step): act, env step,
// render + encode, replay row, then per update the method's reward and head training beside the
// SAC update; episode ends feed the method and the reflections; evaluation, logs, checkpoints,
// resume, and SIGINT/SIGTERM handling.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "experiments/evaluate.h"
#include "experiments/run_config.h"
#include "experiments/run_dir.h"
#include "experiments/train_env.h"

namespace lagea::experiments {

using EnvFactory = std::function<std::unique_ptr<TrainEnv>(const env::EnvConfig&)>;

struct TrainOptions {
  RunConfig config;
  std::filesystem::path run_dir;
  bool resume = false;  // continue from run_dir/checkpoints/latest.ckpt
  EnvFactory make_env = make_task_env;
  std::FILE* out = stdout;  // progress; a TTY gets one updating line, else one line per eval
};

struct TrainResult {
  std::filesystem::path run_dir;
  int64_t steps = 0;
  int64_t resumed_from = 0;  // step this session started at (0 for a new run)
  int64_t episodes = 0;
  bool interrupted = false;  // stopped by SIGINT/SIGTERM (checkpoint written)
  double wall_s = 0;         // over all sessions of the run
  EvalResult last_eval;
  double best_success = 0;         // best eval success_final
  int64_t first_solved_step = -1;  // first eval with success_final = 1, -1 if none
  int64_t diverged_episodes = 0;   // episodes the simulation's divergence ended
};

// Runs (or resumes) training to config.train.steps; writes every run-dir file.
TrainResult train(TrainOptions options);

// Seed of the evaluation episodes of a run: every evaluation, in training or by `lagea eval`,
// sees the same episodes.
uint64_t eval_seed(int64_t run_seed);

// summary.json of a run directory as a TrainResult-like JSON text (for `lagea train --json`).
std::string summary_json(const TrainResult& result, const RunConfig& config);

}  // namespace lagea::experiments

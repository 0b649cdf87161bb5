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
#include "experiments/train_result.h"

namespace lagea::experiments {

struct TrainOptions {
  RunConfig config;
  std::filesystem::path run_dir;
  bool resume = false;   // continue from run_dir/checkpoints/latest.ckpt
  bool restart = false;  // run_dir holds a run stopped before its first checkpoint: start it over
  EnvFactory make_env = make_task_env;
  std::FILE* out = stdout;  // progress; a TTY gets one updating line, else one line per eval
};

// Runs (or resumes) training to config.train.steps; writes every run-dir file.
TrainResult train(TrainOptions options);

// Seed of the evaluation episodes of a run: every evaluation, in training or by `lagea eval`,
// sees the same episodes.
uint64_t eval_seed(int64_t run_seed);

// summary.json of a run directory as a TrainResult-like JSON text (for `lagea train --json`).
std::string summary_json(const TrainResult& result, const RunConfig& config);

}  // namespace lagea::experiments

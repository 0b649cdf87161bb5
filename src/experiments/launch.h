// What `lagea train` and `lagea eval` do between parsing flags and running, as library
// functions the tests call too.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/trainer.h"

namespace lagea::experiments {

struct TrainArgs {
  std::optional<std::string> task, variant, method;
  std::optional<int64_t> steps, seed;
  std::optional<int> threads;
  std::string config_file;        // --config FILE.toml
  std::vector<std::string> sets;  // --set key=value, in order
  std::string run_dir;            // --run-dir; empty: runs/<task>__<method>__<seed>__<time>
  std::string resume;             // --resume DIR
};

// The configuration is built in layers, later winning: defaults (or, when resuming, the run's
// config.toml), --config, --set, then the dedicated flags (--task is env.task, --steps is
// train.steps, ...). Throws lagea::Error for unknown keys, bad values, a missing run directory
// to resume or an existing one to start. --resume of a run stopped before its first checkpoint
// plans a restart from step 0 with its config.
TrainOptions plan_training(const TrainArgs& args);

struct EvalArgs {
  std::string run_dir;
  std::string checkpoint = "latest";  // "latest" or a checkpoint file
  std::optional<int> episodes;        // default: the run's eval protocol
  std::string camera;                 // "": the task family's default camera
  std::string video;                  // GIF of the episodes ("" = none)
  int video_size = 256;
};

struct RunEvaluation {
  EvalResult result;
  int64_t step = 0;  // env steps the run had taken when the checkpoint was written
};

// Loads the run's configuration and the checkpoint's agent and evaluates the deterministic
// policy.
RunEvaluation evaluate_run(const EvalArgs& args, std::FILE* out = stdout);

}  // namespace lagea::experiments

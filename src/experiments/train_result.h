// What a training run reports when train() returns (and summary.json records).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "experiments/evaluate.h"

namespace lagea::experiments {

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
  // feedback methods: the feedback channel's counts at the end (FeedbackChannel::columns()
  // names without "fb_"); empty without feedback
  std::vector<std::pair<std::string, int64_t>> feedback;
  // this session's wall time per env step by stage (StageClock), in ms
  std::vector<std::pair<std::string, double>> ms_per_step;
  // this session's GEMM multiply-adds (learn::mlp) per env step after the warm-up
  double gemm_multiply_adds_per_step = 0;
};

}  // namespace lagea::experiments

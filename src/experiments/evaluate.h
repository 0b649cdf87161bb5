// Evaluation protocol (method.md): the deterministic policy (tanh of the mean) for K episodes;
// success is read at the final step, and also reported as "at any step".
#pragma once

#include <functional>
#include <span>

#include "experiments/train_env.h"

namespace lagea::experiments {

struct EvalResult {
  int episodes = 0;
  double success_final = 0;   // fraction of episodes whose last step satisfies the success test
  double success_any = 0;     // fraction with a success at any step
  double mean_return = 0;     // of the environment's reward
  double progress_mean = 0;   // the task's progress (env::Step), mean over each episode's steps
  double progress_final = 0;  // the task's progress at each episode's last step
};

using Policy = std::function<void(std::span<const float> obs, std::span<float> action)>;

// Runs `episodes` episodes whose seeds derive from `seed` alone, so every evaluation of a run
// sees the same episodes. `after_step` (optional) sees the env after each step, e.g. for video.
EvalResult evaluate(TrainEnv& env, const Policy& policy, int episodes, uint64_t seed,
                    const std::function<void(TrainEnv&)>& after_step = {});

}  // namespace lagea::experiments

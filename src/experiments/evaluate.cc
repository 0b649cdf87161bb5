#include "experiments/evaluate.h"

#include "core/rng.h"

namespace lagea::experiments {

EvalResult evaluate(TrainEnv& env, const Policy& policy, int episodes, uint64_t seed,
                    const std::function<void(TrainEnv&)>& after_step) {
  EvalResult result{.episodes = episodes};
  std::vector<float> action(env.action_dim());
  for (int e = 0; e < episodes; ++e) {
    EnvStep s = env.reset(Rng::derive(seed, e).next_u64());
    bool any = false;
    double ret = 0, progress = 0;
    int steps = 0;
    do {
      policy(s.obs, action);
      s = env.step(action);
      if (after_step) after_step(env);
      ret += s.reward;
      progress += s.progress;
      ++steps;
      any = any || s.success;
    } while (!s.terminated && !s.truncated);
    result.success_final += s.success;
    result.success_any += any;
    result.mean_return += ret;
    result.progress_mean += progress / steps;
    result.progress_final += s.progress;
  }
  result.success_final /= episodes;
  result.success_any /= episodes;
  result.mean_return /= episodes;
  result.progress_mean /= episodes;
  result.progress_final /= episodes;
  return result;
}

}  // namespace lagea::experiments

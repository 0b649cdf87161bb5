// The environment as the training loop needs it. The loop never names a concrete environment, so
// tests drive it with a toy task and the CLI with Meta-World (env::Environment).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "env/environment.h"
#include "render/image.h"

namespace lagea::experiments {

struct EnvStep {
  std::vector<float> obs;   // (obs_dim)
  float reward = 0;         // what the environment pays (sparse success - 1, or dense)
  bool terminated = false;  // true terminal state: no bootstrap
  bool truncated = false;   // time limit: bootstrap, new episode
  bool success = false;     // the task's success test after this step
  env::StepInfo info;       // privileged state for feedback (Meta-World only, else default)
};

class TrainEnv {
 public:
  virtual ~TrainEnv() = default;
  virtual int obs_dim() const = 0;
  virtual int action_dim() const = 0;
  // Starts an episode that must be a pure function of `seed` (resume replays episodes).
  virtual EnvStep reset(uint64_t seed) = 0;
  virtual EnvStep step(std::span<const float> action) = 0;
  // Whether the evaluation protocol treats the task as fixed-goal (one episode suffices).
  virtual bool fixed_goal() const = 0;
  // The Meta-World environment underneath, for hooks that render or read privileged state;
  // nullptr for environments that have none.
  virtual env::Environment* environment() { return nullptr; }
};

// Meta-World through env::Environment.
std::unique_ptr<TrainEnv> make_metaworld_env(const env::EnvConfig& config);

}  // namespace lagea::experiments

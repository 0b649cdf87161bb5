// The environment as the training loop needs it. The loop never names a concrete environment:
// tests drive it with toy tasks, the CLI with a task family's env::Environment. Beyond RL
// (reset/step), the shaping methods need the task's instruction, frames from a camera, the goal
// image and an episode recorder for reflections; an environment without them says so with a
// lagea::Error when a method asks.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "env/environment.h"
#include "feedback/env_record.h"
#include "render/image.h"

namespace lagea::experiments {

struct EnvStep {
  std::vector<float> obs;   // (obs_dim)
  float reward = 0;         // what the environment pays (sparse success - 1, or dense)
  bool terminated = false;  // true terminal state: no bootstrap
  bool truncated = false;   // time limit (or divergence): bootstrap, new episode
  bool diverged = false;    // the simulation diverged: the episode ends (truncated), run goes on
  bool success = false;     // the task's success test after this step
  double progress = 0;      // the task's progress in [0, 1] after this step (env::Step)
  env::StepInfo info;       // privileged state for feedback (task environments, else default)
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

  // For the shaping methods; the defaults throw lagea::Error naming what is missing.
  virtual std::string instruction() const;
  virtual std::string default_camera() const;
  // The current state from `camera`, w x h (after reset or step).
  virtual render::Image render(const std::string& camera, int width, int height);
  // The task's goal image from `camera` (its run configuration, rendered as training frames).
  virtual render::Image goal_image(const std::string& camera, int width, int height) const;
  // An empty record of this task's episodes for a reflection, frames kept at
  // feedback::frame_steps(horizon, num_frames).
  virtual feedback::EpisodeRecorder episode_recorder(int num_frames) const;
  // The task's scripted expert's action for the current state.
  virtual std::vector<float> expert_action() const;
};

// A task of any registered family through env::Environment.
std::unique_ptr<TrainEnv> make_task_env(const env::EnvConfig& config);
// What makes the loop's environments (make_task_env, or a test's toy task).
using EnvFactory = std::function<std::unique_ptr<TrainEnv>(const env::EnvConfig&)>;

}  // namespace lagea::experiments

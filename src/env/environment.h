// A Gymnasium-style Meta-World environment over one task: reset(seed) -> (obs, info),
// step(action) -> (obs, reward, terminated, truncated, info). 39-D observation, 4-D action in
// [-1, 1], frame skip 5, 500-step horizon, truncation only. Each environment owns its model copy,
// its state and its Rng: the same seed gives a bit-identical episode.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/image.h"
#include "sim/physics.h"
#include "tasks/task.h"

namespace lagea::render {
class Renderer;
}

namespace lagea::env {

struct EnvConfig {
  std::string task = "reach";      // "drawer-open", "drawer-open-v2", "drawer-open-v2-goal-hidden"
  std::string variant = "random";  // fixed | random; a -goal-hidden/-goal-observable name wins
  int64_t seed = 0;                // run seed: the fixed variant's configuration comes from it
  std::string assets = "";         // "" = our scenes; else a Meta-World asset dir (sawyer_xyz/)
  std::string reward = "sparse";   // sparse: success - 1 (LaGEA); dense: oracle shaping

  template <class V>
  void visit(V& v) {
    v("task", task, "task name, with or without -v2 and a -goal-hidden/-goal-observable suffix");
    v.choice("variant", variant, {"fixed", "random"},
             "fixed: configuration sampled once per run, goal hidden; random: resampled per reset");
    v("seed", seed, "run seed; the fixed variant's configuration is drawn from it");
    v("assets", assets,
      "empty for our scenes, else the Meta-World asset directory (upstream scenes)");
    v.choice("reward", reward, {"sparse", "dense"}, "sparse success-1 as in LaGEA; dense = oracle");
  }
};

// Privileged state for feedback, shaping and tests (never part of the observation).
struct StepInfo {
  bool success = false;            // the task's success test on this step's state
  std::array<double, 3> hand{};    // `hand` body position
  std::array<double, 3> tcp{};     // finger-pad midpoint
  std::array<double, 3> object{};  // task object position (observation slots 4:7)
  std::array<double, 3> goal{};    // goal position (also when the goal slot is hidden)
  double finger_opening = 0;       // observation slot 3
  int num_contacts = 0;            // mjData::ncon
  bool object_grasped = false;     // both pads touch the task's object
  int elapsed_steps = 0;           // env steps since reset
};

struct Step {
  std::vector<float> obs;  // (39)
  double reward = 0;
  bool terminated = false;  // always false: Meta-World never terminates early
  bool truncated = false;   // true at the horizon
  StepInfo info;
};

class Environment {
 public:
  static constexpr int kObsDim = 39;
  static constexpr int kActionDim = 4;
  static constexpr int kHorizon = 500;
  static constexpr int kFrameSkip = 5;
  // Dense rewards span 0..10 as upstream's shaped rewards do: SAC's temperature (alpha 1 at
  // the start) is tuned to that scale, and a 0..1 reward is drowned by the entropy bonus.
  static constexpr double kDenseRewardScale = 10.0;

  // Throws lagea::Error for an unknown task, a missing assets directory or scene.
  explicit Environment(const EnvConfig& config);
  ~Environment();
  Environment(Environment&&) noexcept;
  Environment& operator=(Environment&&) noexcept;

  // Starts an episode. A seed re-seeds the environment's Rng (random variant: new configuration);
  // without one the stream continues. The fixed variant keeps its run configuration regardless.
  Step reset(std::optional<uint64_t> seed = {});
  // Applies a 4-D action (clipped to [-1, 1]); throws lagea::Error for a wrong size or NaN.
  Step step(std::span<const float> action);

  int obs_dim() const { return kObsDim; }
  int action_dim() const { return kActionDim; }
  int horizon() const { return kHorizon; }
  bool goal_observable() const { return !fixed_; }
  const EnvConfig& config() const { return config_; }
  const tasks::TaskInfo& task() const { return task_->info(); }
  const tasks::Configuration& configuration() const { return configuration_; }
  const sim::Physics& physics() const { return *physics_; }

  // A training frame of the current state: `camera` at w x h, right side up, rows top-down. The
  // one function every frame (training, goal images, videos) goes through. Owns a Renderer,
  // created on first use (on the calling thread).
  render::Image render(const std::string& camera, int width, int height);
  // The scripted expert's action for the current state.
  std::vector<float> expert_action() const;

 private:
  tasks::Scene scene() const;
  void reset_hand();
  std::vector<float> observe();
  StepInfo make_info() const;

  EnvConfig config_;
  bool fixed_ = false;
  std::unique_ptr<tasks::Task> task_;
  std::shared_ptr<mjModel> model_;  // private copy: place() edits fixture poses in it
  std::unique_ptr<sim::Physics> physics_;
  std::unique_ptr<tasks::Gripper> gripper_;
  std::unique_ptr<render::Renderer> renderer_;
  Rng rng_;
  tasks::Configuration configuration_;
  std::array<float, 18> previous_{};  // last frame's observation slots 0:18
  int elapsed_ = 0;
};

}  // namespace lagea::env

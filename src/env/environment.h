// A Gymnasium-style environment over one task of any registered family: reset(seed) -> (obs,
// info), step(action) -> (obs, reward, terminated, truncated, info). Spaces, horizon, substeps and
// the default camera come from the task's family (tasks/family.h; Meta-World: 39-D observation,
// 4-D action in [-1, 1], frame skip 5, 500 steps); the family's embodiment applies actions and
// writes observations. Truncation only. Each environment owns its model copy, its state and its
// Rng: the same seed gives a bit-identical episode.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "render/image.h"
#include "sim/physics.h"
#include "tasks/family.h"

namespace lagea::render {
class Renderer;
}

namespace lagea::env {

struct EnvConfig {
  std::string task = "reach";
  std::string variant = "random";
  int64_t seed = 0;
  std::string assets = "";
  std::string reward = "sparse";

  template <class V>
  void visit(V& v) {
    v("task", task, "task name, with or without -v2 and a -goal-hidden/-goal-observable suffix");
    v.choice("variant", variant, {"fixed", "random"},
             "fixed: configuration sampled once per run, goal hidden; random: resampled per reset");
    v("seed", seed, "run seed; the fixed variant's configuration is drawn from it", at_least(0));
    v("assets", assets,
      "empty for our scenes, else the family's upstream asset directory (Meta-World: sawyer_xyz/ "
      "inside)");
    v.choice("reward", reward, {"sparse", "dense"}, "sparse success-1 as in LaGEA; dense = oracle");
  }
};

// Privileged state for feedback, shaping and tests (never part of the observation).
struct StepInfo {
  bool success = false;            // the task's success test on this step's state
  std::array<double, 3> hand{};    // the embodiment's hand (Meta-World: `hand` body)
  std::array<double, 3> tcp{};     // tool centre point (Meta-World: finger-pad midpoint)
  std::array<double, 3> object{};  // task object position
  std::array<double, 3> goal{};    // goal position (also when the goal slot is hidden)
  double finger_opening = 0;       // 1 open (Meta-World: observation slot 3)
  int num_contacts = 0;            // mjData::ncon
  bool object_grasped = false;     // the fingers hold the task's object
  int elapsed_steps = 0;           // env steps since reset
};

struct Step {
  std::vector<float> obs;  // (obs_dim)
  double reward = 0;
  bool terminated = false;  // always false: no family so far terminates early
  bool truncated = false;   // true at the horizon, and when the simulation diverged
  // MuJoCo found the state unphysical (bad qacc/qvel/qpos) during this step and reset it: the
  // episode ends here (truncated), obs and info show MuJoCo's reset state, the reward is a failed
  // step's (sparse -1, dense 0), and step() throws until reset(). The training loop counts it in
  // its metrics and logs a warning.
  bool diverged = false;
  // The task's dense progress in [0, 1] (Task::dense_reward) after the action, whatever
  // env.reward pays (0 when diverged): evaluation reports how near a policy gets where it fails.
  double progress = 0;
  StepInfo info;
};

class Environment {
 public:
  // Throws lagea::Error for an unknown task, a missing assets directory or scene.
  explicit Environment(const EnvConfig& config);
  ~Environment();
  Environment(Environment&&) noexcept;
  Environment& operator=(Environment&&) noexcept;

  // Starts an episode. A seed re-seeds the environment's Rng (random variant: new configuration);
  // without one the stream continues. The fixed variant keeps its run configuration regardless.
  Step reset(std::optional<uint64_t> seed = {});
  // Applies an action_dim() action (clipped to [-1, 1]); throws lagea::Error for a wrong size,
  // a non-finite value, or a step after the horizon or a divergence.
  Step step(std::span<const float> action);

  const tasks::Family& family() const { return *family_; }
  int obs_dim() const { return tasks::obs_dim(*family_, task_->info()); }
  int action_dim() const { return family_->action_dim; }
  int horizon() const { return family_->horizon; }
  int substeps() const { return family_->substeps; }  // mj_step calls per env step
  const std::string& default_camera() const { return family_->default_camera; }
  bool goal_observable() const { return !fixed_; }
  const EnvConfig& config() const { return config_; }
  const tasks::TaskInfo& task() const { return task_->info(); }
  const tasks::Configuration& configuration() const { return configuration_; }
  const sim::Physics& physics() const { return *physics_; }

  // A training frame of the current state: `camera` ("" = default_camera()) at w x h, right side
  // up, rows top-down. The one function every frame (training, goal images, videos) goes through.
  // Owns a Renderer, created on first use (on the calling thread).
  render::Image render(const std::string& camera, int width, int height);
  // Poses the current episode's goal as reached, for a goal image (tasks::Task::pose_goal); false
  // where the task cannot. The episode is over afterwards: reset() before stepping again.
  bool pose_goal();
  // The scripted expert's action for the current state.
  std::vector<float> expert_action() const;

 private:
  tasks::Scene scene() const;
  std::vector<float> observe(bool first);
  StepInfo make_info() const;

  EnvConfig config_;
  const tasks::Family* family_ = nullptr;
  bool fixed_ = false;
  std::unique_ptr<tasks::Task> task_;
  std::shared_ptr<mjModel> model_;  // private copy: place() edits fixture poses in it
  std::unique_ptr<sim::Physics> physics_;
  std::unique_ptr<tasks::Embodiment> embodiment_;
  std::unique_ptr<render::Renderer> renderer_;
  Rng rng_;
  tasks::Configuration configuration_;
  int elapsed_ = 0;
};

}  // namespace lagea::env

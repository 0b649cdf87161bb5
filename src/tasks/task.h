// The task contract. A task is one small class in one file of its family's folder plus one line
// in that family's task list (e.g. src/tasks/metaworld/family.cc). It is written against named
// scene elements and its family's embodiment (hand, tcp, finger opening, grasp), never against a
// robot class. A Meta-World task works on both our scenes (scenes/metaworld/) and the upstream
// ones (<assets>/sawyer_xyz/), which name the elements the same way (docs/tasks.md).
//
// Adding a task: docs/tasks.md, "Adding a task". A task keeps no reference to the physics: every
// call receives the episode's Scene.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "sim/physics.h"
#include "tasks/embodiment.h"

namespace lagea::tasks {

// What a task is, independent of any episode.
struct TaskInfo {
  using Qpos = std::vector<std::pair<std::string, std::vector<double>>>;  // joint -> qpos values
  std::string name;               // the family's canonical name, e.g. "reach-v2"
  std::string family;             // the family that lists it, e.g. "metaworld"
  std::string instruction;        // the LaGEA text instruction
  std::string scene;              // our scene, relative to scenes/ (or absolute)
  std::string upstream_scene;     // file in <assets>/<family upstream_dir>/; "" if there is none
  Vec3 hand_init_pos{};           // where the embodiment puts the hand at reset (its meaning)
  bool goal_is_for_hand = false;  // the goal is where the hand must go (reach), not an object
  bool needs_grasp = false;       // success needs the hand on an object (push, pick-place, peg)
  int obs_dim = 0;                // observation size where it differs from the family's, else 0
  // Joint positions the embodiment sets before driving the hand to its start (upstream's
  // initial_qpos: Fetch's robot base slides and object); each joint's qpos values in order.
  Qpos initial_qpos;
};

// One episode's sampled configuration (upstream ranges). The meaning of `object` and `extra` is
// the task's: e.g. puck position, button box position; peg-insert puts the box in `extra`.
struct Configuration {
  Vec3 object{};
  Vec3 goal{};
  Vec3 extra{};
  bool operator==(const Configuration&) const = default;
};

// The episode's simulation as a task sees it. `model` is the environment's private, mutable copy
// of the model `physics` simulates: place() may move fixed bodies (button box, peg box) in it.
struct Scene {
  mjModel* model;
  sim::Physics* physics;
  const Embodiment* embodiment;
};

// One expert action in the family's action space (action_dim values; Meta-World: mocap delta in
// [-1, 1]^3, x 1 cm per step, and a gripper command, +1 closes).
using Action = std::vector<float>;

class Task {
 public:
  virtual ~Task() = default;

  virtual const TaskInfo& info() const = 0;
  // Resolves and caches the ids of the scene elements the task uses. Throws lagea::Error naming a
  // missing element. Called once per scene, before any other call below.
  virtual void bind(const sim::Physics& physics) = 0;
  // Draws a configuration from `rng` with the upstream ranges and rejection rules.
  virtual Configuration sample(Rng& rng) const = 0;
  // Puts the configuration into the scene after the hand reset (object qpos, fixture poses,
  // initial joint positions) and runs mj_forward. May refine `config.goal` (e.g. button: the goal
  // is the `hole` site once the box is placed).
  virtual void place(Scene& scene, Configuration& config) const = 0;

  // The task object's position, and its orientation as the family's observation shows it
  // (Meta-World: in the task's upstream order, xyzw or wxyz, or zeros where upstream shows none).
  virtual Vec3 object_pos(const Scene& scene) const = 0;
  virtual std::array<double, 4> object_quat(const Scene& scene) const = 0;
  // Body whose contacts with both finger pads count as a grasp (-1: nothing to grasp).
  virtual int grasp_body() const { return -1; }

  // The task's success test on the current state (upstream thresholds).
  virtual bool success(const Scene& scene, const Configuration& config) const = 0;
  // Dense shaped reward in [0, 1]: the oracle baseline's reward and the reward probe's task
  // progress. The default (src/tasks/task.cc): half for bringing the tcp to the object, half for
  // bringing the object to the goal, 1 at success.
  virtual double dense_reward(const Scene& scene, const Configuration& config) const;

  // Puts the scene in a state that shows the goal reached (Fetch: the object at the goal) for a
  // goal image where the expert does not get there; false where the task has none.
  virtual bool pose_goal(Scene& /*scene*/, const Configuration& /*config*/) const { return false; }

  // Scripted expert: a function of the current state (the phase is read off the state, so it
  // recovers from disturbances and needs no memory).
  virtual Action expert(const Scene& scene, const Configuration& config) const = 0;
};

}  // namespace lagea::tasks

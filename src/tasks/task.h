// The task contract (Meta-World MT10 style). A task is one small class in one file plus one line
// in tasks/registry.cc. It is written once against named scene elements that both our scenes
// (scenes/metaworld/) and the upstream Meta-World scenes (<assets>/sawyer_xyz/) provide:
//   body `hand`, mocap body `mocap`, bodies `rightpad`/`leftpad`, bodies `rightclaw`/`leftclaw`,
//   joints `r_close`/`l_close` driven by two position actuators, and the task's object/goal names
//   as spelled in the upstream XML (e.g. body `obj`, site `goal`, site `hole`).
//
// Adding a task:
//   1. src/tasks/metaworld/<name>.cc: a class deriving from Task and a factory
//      `std::unique_ptr<Task> make_<name>()` in namespace lagea::tasks.
//   2. src/tasks/registry.cc: declare the factory and add it to the table.
//   3. scenes/metaworld/<scene>.xml including common/base.xml and common/gripper.xml.
//   4. tests/tasks/: a hand-placed success case (the registry-wide tests demand one).
// A task keeps no reference to the physics: every call receives the episode's Scene.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>

#include "core/rng.h"
#include "sim/physics.h"
#include "tasks/gripper.h"

namespace lagea::tasks {

using Vec3 = std::array<double, 3>;

// How the object quaternion fills observation slots 7:11 (Meta-World differs per task).
enum class QuatOrder {
  kXyzw,  // reach, push, pick-place, door, peg
  kWxyz,  // drawer-open, button
  kZero,  // drawer-close, window tasks
};

// What a task is, independent of any episode.
struct TaskInfo {
  std::string name;            // upstream name, e.g. "reach-v2"
  std::string instruction;     // the LaGEA text instruction
  std::string scene;           // our scene, relative to scenes/, e.g. "metaworld/reach.xml"
  std::string upstream_scene;  // file in <assets>/sawyer_xyz/, e.g. "sawyer_reach_v2.xml"
  Vec3 hand_init_pos{};        // where the hand is driven at reset
  QuatOrder quat_order = QuatOrder::kXyzw;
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
  const Gripper* gripper;
};

// One expert action: mocap delta in [-1, 1]^3 (x 1 cm per step) and gripper command (+1 closes).
using Action = std::array<float, 4>;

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

  // Observation slots 4:7 and 7:11 (quaternion already in the task's QuatOrder).
  virtual Vec3 object_pos(const Scene& scene) const = 0;
  virtual std::array<double, 4> object_quat(const Scene& scene) const = 0;
  // Body whose contacts with both finger pads count as a grasp (-1: nothing to grasp).
  virtual int grasp_body() const { return -1; }

  // The task's success test on the current state (upstream thresholds).
  virtual bool success(const Scene& scene, const Configuration& config) const = 0;
  // Dense shaped reward in [0, 1] for the oracle baseline; tasks without one return success.
  virtual double dense_reward(const Scene& scene, const Configuration& config) const {
    return success(scene, config) ? 1.0 : 0.0;
  }

  // Scripted expert: a function of the current state (the phase is read off the state, so it
  // recovers from disturbances and needs no memory).
  virtual Action expert(const Scene& scene, const Configuration& config) const = 0;
};

}  // namespace lagea::tasks

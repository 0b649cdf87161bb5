// The robot a task family drives (Meta-World: a floating two-finger gripper on a mocap weld).
// One embodiment per environment, bound to its physics by the family's factory. The environment
// owns the episode loop (seeding, substeps, horizon, reward); the embodiment owns what is
// robot-specific: the start pose, how an action reaches the actuators, the observation layout,
// and the privileged reads that tasks and env::StepInfo use. Like tasks, it keeps no reference to
// the physics: every call receives it.
#pragma once

#include <array>
#include <span>

#include "sim/physics.h"

namespace lagea::tasks {

using Vec3 = std::array<double, 3>;
class Task;
struct TaskInfo;
struct Configuration;
struct Scene;

class Embodiment {
 public:
  virtual ~Embodiment() = default;

  // Drives the robot to the task's start pose after physics.reset(), stepping `substeps` mj_step
  // calls per control step. A divergence shows in physics.diverged().
  virtual void reset(sim::Physics& physics, const TaskInfo& task, int substeps) = 0;
  // Writes one action (the family's action_dim finite values, not yet clipped) into the controls;
  // the environment then steps the physics.
  virtual void act(sim::Physics& physics, std::span<const float> action) = 0;
  // Runs after each env step's substeps (Fetch: holds blocked fingers closed, as upstream's step
  // callback does); not after a divergence.
  virtual void after_step(sim::Physics& /*physics*/) {}
  // Writes the observation of the current state into `obs` (tasks::obs_dim values).
  // `first`: the episode's first observation (after reset). Hides the goal unless
  // `goal_observable`.
  virtual void observe(const Task& task, const Scene& scene, const Configuration& config,
                       bool goal_observable, bool first, std::span<float> obs) = 0;

  // Privileged state (world frame, metres): hand (end-effector) body position.
  virtual Vec3 hand(const sim::Physics& physics) const = 0;
  // Tool centre point: where the fingers meet.
  virtual Vec3 tcp(const sim::Physics& physics) const = 0;
  // Where the controller is driving the hand (a mocap target); the hand itself if there is none.
  virtual Vec3 hand_target(const sim::Physics& physics) const { return hand(physics); }
  // Finger opening, 1 open; robots without fingers report 1.
  virtual double opening(const sim::Physics& physics) const = 0;
  // Whether the fingers hold `body` (-1: never).
  virtual bool grasps(const sim::Physics& physics, int body) const = 0;
};

}  // namespace lagea::tasks

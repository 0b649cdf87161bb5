// Fetch's embodiment (Gymnasium-Robotics v4): the gripper hangs from a mocap body by a weld, an
// action moves the mocap from where the gripper is by 0.05 m x clip(a0:3) with the gripper held
// pointing down, and a3 drives the fingers where the scene has finger actuators (PickAndPlace:
// ctrl = finger qpos + a3, +1 opens); elsewhere the fingers are held closed after every step.
// The observation is upstream's `observation` followed by `desired_goal` (slots in robot.cc).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "tasks/embodiment.h"

namespace lagea::tasks::fetch {

class Robot final : public Embodiment {
 public:
  // Binds the scene's robot by the upstream names; sets the weld's relative pose to identity in
  // `model`. Throws lagea::Error naming a missing element.
  Robot(const sim::Physics& physics, mjModel* model);

  // Upstream's env set-up: initial joint positions, the gripper driven to its start for 10 env
  // steps; computed once, then restored (as upstream restores its saved initial state).
  void reset(sim::Physics& physics, const TaskInfo& task, int substeps) override;
  void act(sim::Physics& physics, std::span<const float> action) override;
  void after_step(sim::Physics& physics) override;
  void observe(const Task& task, const Scene& scene, const Configuration& config,
               bool goal_observable, bool first, std::span<float> obs) override;

  Vec3 hand(const sim::Physics& physics) const override { return physics.body_pos(gripper_); }
  Vec3 tcp(const sim::Physics& physics) const override { return physics.site_pos(grip_); }
  Vec3 hand_target(const sim::Physics& physics) const override;
  // Finger joint positions summed over their 0.1 m range: 1 open, 0 closed.
  double opening(const sim::Physics& physics) const override;
  bool grasps(const sim::Physics& physics, int body) const override;

 private:
  struct Start {  // the state after the set-up, warm start included (every episode is alike)
    std::vector<double> qpos, qvel, act, mocap_pos, mocap_quat, qacc_warmstart;
  };
  void set_up(sim::Physics& physics, const TaskInfo& task, int substeps) const;

  int mocap_, gripper_, grip_, weld_;
  std::array<int, 2> fingers_;            // joints r, l (upstream's robot qpos order)
  std::array<int, 2> finger_bodies_;      // r, l
  std::array<int, 2> actuators_{-1, -1};  // r, l; -1: blocked fingers
  int object_site_ = -1;                  // `object0`; -1 in Reach
  double step_seconds_ = 0.04;            // one env step: velocities are observed per step
  std::optional<Start> start_;
};

std::unique_ptr<Embodiment> make_robot(sim::Physics& physics, mjModel* model);

}  // namespace lagea::tasks::fetch

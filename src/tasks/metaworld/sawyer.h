// Meta-World's embodiment: the gripper hangs from a mocap body by a weld, an action moves the
// mocap (clip(a) / 100 per step, clipped to the hand box) and drives the two finger actuators
// (ctrl = [a3, -a3]), and the 39-D observation is upstream's (slots in sawyer.cc).
#pragma once

#include <array>
#include <memory>

#include "tasks/embodiment.h"
#include "tasks/metaworld/gripper.h"

namespace lagea::tasks::mw {

class Sawyer final : public Embodiment {
 public:
  // Binds the gripper; sets the weld's relative pose to identity in `model` (see sawyer.cc).
  Sawyer(const sim::Physics& physics, mjModel* model);

  void reset(sim::Physics& physics, const TaskInfo& task, int substeps) override;
  void act(sim::Physics& physics, std::span<const float> action) override;
  void observe(const Task& task, const Scene& scene, const Configuration& config,
               bool goal_observable, bool first, std::span<float> obs) override;

  Vec3 hand(const sim::Physics& physics) const override { return gripper_.hand(physics); }
  Vec3 tcp(const sim::Physics& physics) const override { return gripper_.tcp(physics); }
  Vec3 hand_target(const sim::Physics& physics) const override;
  double opening(const sim::Physics& physics) const override { return gripper_.opening(physics); }
  bool grasps(const sim::Physics& physics, int body) const override {
    return gripper_.grasps(physics, body);
  }

 private:
  void hold_orientation(sim::Physics& physics) const;

  Gripper gripper_;
  std::array<float, 18> previous_{};  // last frame's observation slots 0:18
};

std::unique_ptr<Embodiment> make_sawyer(sim::Physics& physics, mjModel* model);

}  // namespace lagea::tasks::mw

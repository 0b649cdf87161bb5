// What reach, push and pick-place share: the puck `obj` on free joint `objjoint`, the `goal`
// site, the upstream sampling (puck and goal boxes, rejected until 0.15 apart in xy), and the
// grasp-carry expert that push and pick-place both use.
#pragma once

#include "tasks/metaworld/common.h"

namespace lagea::tasks::mw {

class PuckTask : public Task {
 public:
  const TaskInfo& info() const override { return info_; }
  void bind(const sim::Physics& physics) override;
  Configuration sample(Rng& rng) const override;
  void place(Scene& scene, Configuration& config) const override;
  Vec3 object_pos(const Scene& scene) const override;
  std::array<double, 4> object_quat(const Scene& scene) const override;
  int grasp_body() const override { return obj_; }

 protected:
  PuckTask(TaskInfo info, Vec3 goal_low, Vec3 goal_high)
      : info_(std::move(info)), goal_low_(goal_low), goal_high_(goal_high) {}
  // Hover over the puck, descend, close, then carry it so that the puck goes to `config.goal`.
  Action carry_expert(const Scene& scene, const Configuration& config) const;

 private:
  TaskInfo info_;
  Vec3 goal_low_, goal_high_;
  int obj_ = -1, joint_ = -1, goal_site_ = -1;
};

}  // namespace lagea::tasks::mw

// What drawer-open and drawer-close share: the cabinet `drawer` placed on the table (upstream
// range), the drawer `drawer_link` on slide `goal_slidey`, the `goal` site, and the handle point
// the observation reports, `drawer_link` + (0, -0.16, 0) (upstream; drawer-close adds 0.05 in z).
#pragma once

#include "tasks/metaworld/articulated.h"

namespace lagea::tasks::mw {

class DrawerTask : public Task {
 public:
  const TaskInfo& info() const override { return info_; }
  void bind(const sim::Physics& physics) override;
  Configuration sample(Rng& rng) const override;
  void place(Scene& scene, Configuration& config) const override;
  Vec3 object_pos(const Scene& scene) const override;
  std::array<double, 4> object_quat(const Scene& scene) const override;

 protected:
  // `goal_offset`: goal relative to the cabinet; `start`: slide position at reset; `z_offset`:
  // added to the reported handle height.
  DrawerTask(TaskInfo info, Vec3 goal_offset, double start, double z_offset)
      : info_(std::move(info)), goal_offset_(goal_offset), start_(start), z_offset_(z_offset) {}
  // The handle point `drawer_link` + (0, -0.16, 0), without the task's z offset.
  Vec3 handle(const Scene& scene) const;

 private:
  TaskInfo info_;
  Vec3 goal_offset_;
  double start_, z_offset_;
  int drawer_ = -1, link_ = -1, slide_ = -1, goal_site_ = -1;
};

}  // namespace lagea::tasks::mw

// What window-open and window-close share: the frame `window` placed on the table, its pane on
// slide `window_slide` (+x opens), the `goal` site, and the observed handle point, a site on the
// pane beside the bar handle (`handleOpenStart` left of it, `handleCloseStart` right of it).
// Success: the handle point's x within 0.05 of the goal's.
#pragma once

#include "tasks/metaworld/articulated.h"

namespace lagea::tasks::mw {

struct WindowSpec {
  Vec3 low, high;    // window position range (upstream)
  Vec3 goal_offset;  // goal relative to the window
  double start;      // slide position at reset
  const char* site;  // the observed handle point
  double direction;  // +1: push the handle towards +x (open), -1: towards -x (close)
};

class WindowTask : public Task {
 public:
  WindowTask(TaskInfo info, WindowSpec spec) : info_(std::move(info)), spec_(spec) {}

  const TaskInfo& info() const override { return info_; }
  void bind(const sim::Physics& physics) override;
  Configuration sample(Rng& rng) const override;
  void place(Scene& scene, Configuration& config) const override;
  Vec3 object_pos(const Scene& scene) const override;
  // Upstream's window observations leave the quaternion slots zero.
  std::array<double, 4> object_quat(const Scene&) const override { return {}; }
  bool success(const Scene& scene, const Configuration& config) const override;
  // Closed fingers as a probe: come in from the front beside the bar, on the side away from the
  // goal, then push the bar along.
  Action expert(const Scene& scene, const Configuration& config) const override;

 private:
  TaskInfo info_;
  WindowSpec spec_;
  int window_ = -1, slide_ = -1, site_ = -1, goal_site_ = -1;
};

}  // namespace lagea::tasks::mw

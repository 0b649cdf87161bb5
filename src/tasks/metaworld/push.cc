// push-v2: move the puck within 5 cm of a goal on the table (the expert grasps and drags it).
#include "tasks/metaworld/puck_task.h"

namespace lagea::tasks {
namespace {

class Push final : public mw::PuckTask {
 public:
  Push()
      : PuckTask({.name = "push-v2",
                  .family = mw::kFamily,
                  .instruction = "Push the puck to the target position.",
                  .scene = "metaworld/push.xml",
                  .upstream_scene = "sawyer_push_v2.xml",
                  .hand_init_pos = {0, 0.6, 0.2},
                  .needs_grasp = true},
                 {-0.1, 0.8, 0.01}, {0.1, 0.9, 0.02}) {}

  // Upstream puts the goal at the puck's height.
  Configuration sample(Rng& rng) const override {
    Configuration c = PuckTask::sample(rng);
    c.goal[2] = c.object[2];
    return c;
  }
  bool success(const Scene& scene, const Configuration& config) const override {
    return mw::distance(object_pos(scene), config.goal) <= 0.05;
  }
  Action expert(const Scene& scene, const Configuration& config) const override {
    return carry_expert(scene, config);
  }
};

}  // namespace

std::unique_ptr<Task> make_push() { return std::make_unique<Push>(); }

}  // namespace lagea::tasks

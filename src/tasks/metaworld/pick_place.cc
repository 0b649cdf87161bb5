// pick-place-v2: carry the puck within 7 cm of a goal that is usually in the air.
#include "tasks/metaworld/puck_task.h"

namespace lagea::tasks {
namespace {

class PickPlace final : public mw::PuckTask {
 public:
  PickPlace()
      : PuckTask({.name = "pick-place-v2",
                  .family = mw::kFamily,
                  .instruction = "Pick up the puck and place it at the target.",
                  .scene = "metaworld/pick_place.xml",
                  .upstream_scene = "sawyer_pick_place_v2.xml",
                  .hand_init_pos = {0, 0.6, 0.2},
                  .needs_grasp = true},
                 {-0.1, 0.8, 0.05}, {0.1, 0.9, 0.3}) {}

  bool success(const Scene& scene, const Configuration& config) const override {
    return mw::distance(object_pos(scene), config.goal) <= 0.07;
  }
  Action expert(const Scene& scene, const Configuration& config) const override {
    return carry_expert(scene, config);
  }
};

}  // namespace

std::unique_ptr<Task> make_pick_place() { return std::make_unique<PickPlace>(); }

}  // namespace lagea::tasks

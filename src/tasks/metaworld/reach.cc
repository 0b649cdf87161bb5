// reach-v2: bring the tool centre point within 5 cm of a goal in the air.
#include <cmath>

#include "tasks/metaworld/puck_task.h"

namespace lagea::tasks {
namespace {

class Reach final : public mw::PuckTask {
 public:
  Reach()
      : PuckTask({.name = "reach-v2",
                  .family = mw::kFamily,
                  .instruction = "Reach a goal position.",
                  .scene = "metaworld/reach.xml",
                  .upstream_scene = "sawyer_reach_v2.xml",
                  .hand_init_pos = {0, 0.6, 0.2},
                  .goal_is_for_hand = true},
                 {-0.1, 0.8, 0.05}, {0.1, 0.9, 0.3}) {}

  bool success(const Scene& scene, const Configuration& config) const override {
    return mw::distance(scene.embodiment->tcp(*scene.physics), config.goal) <= 0.05;
  }
  // Reach has no object to move: 1 at the goal, 0.5 at 10 cm, 0.1 at 30 cm (about the farthest
  // start). The long (Cauchy) tail keeps a gradient everywhere, as upstream's long_tail tolerance.
  double dense_reward(const Scene& scene, const Configuration& config) const override {
    if (success(scene, config)) return 1.0;
    const double d = mw::distance(scene.embodiment->tcp(*scene.physics), config.goal) / 0.1;
    return 1.0 / (1.0 + d * d);
  }
  Action expert(const Scene& scene, const Configuration& config) const override {
    return mw::move(scene.embodiment->tcp(*scene.physics), config.goal, -1.0f);
  }
};

}  // namespace

std::unique_ptr<Task> make_reach() { return std::make_unique<Reach>(); }

}  // namespace lagea::tasks

// FetchReach-v4: bring the grip within 5 cm of a goal in the air; no object, fingers blocked.
#include "tasks/fetch/fetch_task.h"

namespace lagea::tasks {
namespace {

class Reach final : public fetch::FetchTask {
 public:
  Reach()
      : FetchTask({.name = "FetchReach-v4",
                   .family = fetch::kFamily,
                   .instruction = "Move the gripper to the desired 3D goal position.",
                   .scene = "fetch/reach.xml",
                   .upstream_scene = "reach.xml",
                   .hand_init_pos = {-0.498, 0.005, -0.431 + 0.2},
                   .goal_is_for_hand = true,
                   .obs_dim = 13,
                   .initial_qpos = fetch::initial_qpos(0.405)},
                  {.target_range = 0.15}) {}

  Action expert(const Scene& scene, const Configuration& config) const override {
    return fetch::move(scene.embodiment->tcp(*scene.physics), config.goal, -1.0f);
  }
};

}  // namespace

std::unique_ptr<Task> make_fetch_reach() { return std::make_unique<Reach>(); }

}  // namespace lagea::tasks

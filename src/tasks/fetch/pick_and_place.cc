// FetchPickAndPlace-v4: grasp the block and carry it within 5 cm of a goal on the table or up
// to 45 cm above it; the fingers are driven (+1 opens).
#include "tasks/fetch/fetch_task.h"

namespace lagea::tasks {
namespace {

class PickAndPlace final : public fetch::FetchTask {
 public:
  PickAndPlace()
      : FetchTask({.name = "FetchPickAndPlace-v4",
                   .family = fetch::kFamily,
                   .instruction = "Pick up the box and place it at the desired 3D goal position.",
                   .scene = "fetch/pick_and_place.xml",
                   .upstream_scene = "pick_and_place.xml",
                   .hand_init_pos = {-0.498, 0.005, -0.431 + 0.2},
                   .needs_grasp = true,
                   .initial_qpos = fetch::initial_qpos(0.405, Vec3{1.25, 0.53, 0.4})},
                  {.object_range = 0.15, .target_range = 0.15, .target_in_air = true}) {}

  // Hover over the block open, descend, close, then carry it so that the block goes to the goal.
  Action expert(const Scene& scene, const Configuration& config) const override {
    const sim::Physics& p = *scene.physics;
    const Vec3 grip = scene.embodiment->tcp(p);
    const Vec3 block = object_pos(scene);
    // Closed on the 5 cm block the fingers stop at an opening of about 0.5 (empty: 0).
    const bool held = scene.embodiment->grasps(p, grasp_body()) ||
                      (scene.embodiment->opening(p) < 0.55 && distance(grip, block) < 0.02);
    if (held) return fetch::move(block, config.goal, -1.0f);
    const bool above = xy_distance(grip, block) < 0.01;
    const bool low = grip[2] - block[2] < 0.01;
    if (above && low) return fetch::move(grip, block, -1.0f);
    if (!above) return fetch::move(grip, add(block, {0, 0, 0.08}), 1.0f);
    return fetch::move(grip, block, 1.0f);
  }
};

}  // namespace

std::unique_ptr<Task> make_fetch_pick_and_place() { return std::make_unique<PickAndPlace>(); }

}  // namespace lagea::tasks

// FetchPush-v4: push the block within 5 cm of a goal on the table; fingers blocked.
#include "tasks/fetch/fetch_task.h"

namespace lagea::tasks {
namespace {

// The block stops as soon as nothing pushes it, but a fast push tips it over (finger and table
// friction are both 1): 1.5 cm per step (0.375 m/s).
double steady(double) { return 0.015; }

class Push final : public fetch::FetchTask {
 public:
  Push()
      : FetchTask({.name = "FetchPush-v4",
                   .family = fetch::kFamily,
                   .instruction = "Push the box until it reaches the desired goal position.",
                   .scene = "fetch/push.xml",
                   .upstream_scene = "push.xml",
                   .hand_init_pos = {-0.498, 0.005, -0.431},
                   .initial_qpos = fetch::initial_qpos(0.405, Vec3{1.25, 0.53, 0.4})},
                  {.object_range = 0.15, .target_range = 0.15}) {}

  Action expert(const Scene& scene, const Configuration& config) const override {
    return fetch::push_expert(scene, config, object_pos(scene), steady);
  }
};

}  // namespace

std::unique_ptr<Task> make_fetch_push() { return std::make_unique<Push>(); }

}  // namespace lagea::tasks

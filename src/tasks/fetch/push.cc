// FetchPush-v4: push the block within 5 cm of a goal on the table; fingers blocked.
#include <algorithm>
#include <cmath>

#include "tasks/fetch/fetch_task.h"

namespace lagea::tasks {
namespace {

using fetch::move;

// The closed fingers are 2.7 cm thick: touching the 5 cm block, the grip is 4 cm from its centre.
// Approach from 6.5 cm (clear of a turned block), push a little below the centre so that the block
// does not tip, and stop 2 cm from the goal rather than risk a second approach.
constexpr double kContact = 0.04, kApproach = 0.065, kHover = 0.06, kDone = 0.02;
// The block stops as soon as nothing pushes it, but a fast push tips it over (finger and table
// friction are both 1): 1.5 cm per step (0.375 m/s).
constexpr double kPushStep = 0.015;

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

  // Rise, travel above the block to behind it on the line from the goal, descend, and push along
  // the line, steering back onto it. A block at the table's far edge whose goal is back toward the
  // robot needs the grip beyond its reach (x = 1.506 at that height): those episodes fail.
  Action expert(const Scene& scene, const Configuration& config) const override {
    const Vec3 grip = scene.embodiment->tcp(*scene.physics);
    const Vec3 object = object_pos(scene);
    const double remaining = xy_distance(object, config.goal);
    if (remaining < kDone) return move(grip, grip, -1.0f);
    const Vec3 dir = {(config.goal[0] - object[0]) / remaining,
                      (config.goal[1] - object[1]) / remaining, 0};
    const Vec3 rel = sub(grip, object);
    const double along = rel[0] * dir[0] + rel[1] * dir[1];
    const double lateral = std::abs(rel[0] * dir[1] - rel[1] * dir[0]);
    const bool low = grip[2] < object[2] + 0.02;
    const double z = object[2] - 0.01;
    if (low && along < -0.015 && lateral < 0.025) {  // in place: push along the line
      Action a =
          move(grip, {object[0] - kContact * dir[0], object[1] - kContact * dir[1], z}, -1.0f);
      const double push = std::min(kPushStep, remaining) / fetch::kActionScale;
      for (int i = 0; i < 2; ++i)
        a[i] = static_cast<float>(std::clamp(a[i] + push * dir[i], -1.0, 1.0));
      return a;
    }
    const Vec3 behind = {object[0] - kApproach * dir[0], object[1] - kApproach * dir[1], z};
    if (xy_distance(grip, behind) > 0.015) {  // travel above the object's height
      if (low) return move(grip, {grip[0], grip[1], object[2] + kHover}, -1.0f);
      return move(grip, {behind[0], behind[1], object[2] + kHover}, -1.0f);
    }
    return move(grip, behind, -1.0f);
  }
};

}  // namespace

std::unique_ptr<Task> make_fetch_push() { return std::make_unique<Push>(); }

}  // namespace lagea::tasks

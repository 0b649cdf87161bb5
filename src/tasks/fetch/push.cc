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
// Below this height over the block's centre the closed fingers' tips cannot pass over it.
constexpr double kClearance = 0.04;

// The arm reaches x = 1.506, so a block at the table's far edge whose goal is back toward the
// robot cannot be got behind. It is rolled toward the robot instead (~4 cm a roll): the fingers
// press on its top just inside the near edge and pull, so that friction tips it over that edge
// (the block's friction on the table grows with the press as fast as the fingers' does, so it
// tips rather than slides). Chosen on seeds 1000-1099, our scenes (95 % with these, 87 % without
// the roll; each constant's neighbours below and above give 93-96 %): roll where the approach
// point lies beyond x = 1.52 (up to there the descent's 1.5 cm tolerance still gets behind),
// fingers 1.8 cm inside the edge (1.4, 2.2), pulled 1.25 cm per step (1.0, 1.5).
constexpr double kRollBeyondX = 1.52, kRollGrip = 0.018, kRollPull = 0.0125;
constexpr double kHalfSize = 0.025;  // the block's half edge
constexpr double kRollLow = 0.015;   // the grip this close above the block's top presses on it
constexpr double kOverTop = 0.05;    // a grip this high above the block's top passes over it
// A block is mid-roll while none of its axes is within 5 degrees of vertical.
constexpr double kUpright = 0.996;

double uprightness(const std::array<double, 4>& q) {  // the largest |z| of the block's axes
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return std::max({std::abs(2 * (x * z - w * y)), std::abs(2 * (y * z + w * x)),
                   std::abs(1 - 2 * (x * x + y * y))});
}

// One step of the roll; `top` is the resting block's top face height, `rolling` says the block is
// tipping under fingers already pressed low on its near side.
Action roll(const Vec3& grip, const Vec3& object, double top, bool rolling) {
  const double near = object[0] - kHalfSize, press_x = near + kRollGrip;
  const bool pressing =
      grip[2] < top + kRollLow && grip[0] > near + 0.004 && grip[0] < press_x + 0.006;
  if (rolling || pressing) {
    Action a = move(grip, {grip[0], object[1], top}, -1.0f);
    a[0] = static_cast<float>(-kRollPull / fetch::kActionScale);
    return a;
  }
  const double gap = std::hypot(press_x - grip[0], object[1] - grip[1]);
  if (gap < 0.006) return move(grip, {press_x, object[1], top}, -1.0f);
  if (gap < 0.06 && grip[2] < top + 0.02)
    return move(grip, {grip[0], grip[1], top + kOverTop}, -1.0f);
  return move(grip, {press_x, object[1], top + 0.04}, -1.0f, 1.0);
}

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
  // the line, steering back onto it; a block too far out to get behind is rolled in first.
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
    const double top = config.goal[2] + kHalfSize;  // the goal lies on the table
    // Mid-roll the block is tilted and the fingers low on its near side; a block knocked over
    // elsewhere is pushed as it lies.
    const bool rolling = uprightness(object_quat(scene)) < kUpright && grip[2] < top + kRollLow &&
                         grip[0] < object[0];
    if (rolling || object[0] - kApproach * dir[0] > kRollBeyondX)
      return roll(grip, object, top, rolling);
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
    const bool over_block =
        std::abs(rel[0]) < 0.05 && std::abs(rel[1]) < 0.04;  // e.g. after a roll
    if (xy_distance(grip, behind) > 0.015) {                 // travel above the object's height
      if (low) return move(grip, {grip[0], grip[1], object[2] + kHover}, -1.0f);
      if (over_block && along > 0 && grip[2] < object[2] + kClearance)
        return move(grip, {grip[0], grip[1], top + kOverTop}, -1.0f);
      return move(grip, {behind[0], behind[1], object[2] + kHover}, -1.0f);
    }
    return move(grip, behind, -1.0f);
  }
};

}  // namespace

std::unique_ptr<Task> make_fetch_push() { return std::make_unique<Push>(); }

}  // namespace lagea::tasks

// FetchSlide-v4: strike the puck so that it slides to rest within 5 cm of a goal on the long
// low-friction table, mostly beyond the arm's reach; fingers blocked.
#include <algorithm>
#include <cmath>

#include "tasks/fetch/fetch_task.h"

namespace lagea::tasks {
namespace {

// The speed profile's deceleration and the distance short of the goal it aims at, chosen by the
// expert's final-step success over seeds 1000-1029 (a 0.3-2.2 m/s^2 x 0-8 cm grid: 0-37 %).
// MuJoCo's soft friction lets the puck creep on at low speed, so neither is friction x g.
constexpr double kDeceleration = 1.6;  // m/s^2
constexpr double kCreep = 0.08;        // m
constexpr double kStepSeconds = 0.04;

// The speed from which the puck slides `remaining` metres to rest, in metres per env step.
double rest_at_goal(double remaining) {
  return std::sqrt(2 * kDeceleration * std::max(0.0, remaining - kCreep)) * kStepSeconds;
}

class Slide final : public fetch::FetchTask {
 public:
  Slide()
      : FetchTask({.name = "FetchSlide-v4",
                   .family = fetch::kFamily,
                   .instruction = "Hit the puck so it slides and rests at the desired goal.",
                   .scene = "fetch/slide.xml",
                   .upstream_scene = "slide.xml",
                   .hand_init_pos = {-0.498, 0.005, -0.431 - 0.02},
                   .initial_qpos = fetch::initial_qpos(0.05, Vec3{1.7, 1.1, 0.41})},
                  {.object_range = 0.1, .target_range = 0.3, .target_offset = {0.4, 0, 0}}) {}

  Action expert(const Scene& scene, const Configuration& config) const override {
    return fetch::push_expert(scene, config, object_pos(scene), rest_at_goal);
  }
};

}  // namespace

std::unique_ptr<Task> make_fetch_slide() { return std::make_unique<Slide>(); }

}  // namespace lagea::tasks

#include "tasks/metaworld/window_task.h"

#include <cmath>

namespace lagea::tasks::mw {
namespace {

constexpr double kThreshold = 0.05;
constexpr double kSiteToBar = 0.025;  // both handle sites sit about 2.5 cm from the bar's axis
constexpr double kBarRadius = 0.008;
constexpr double kStandOff = 0.045;  // wait this far from the bar's axis before sliding in
constexpr double kFront = 0.07;      // come in from this far in front of the bar
constexpr double kShort = 0.02;      // aim the handle point this far short of the goal
constexpr double kTolerance = 0.012;

}  // namespace

void WindowTask::bind(const sim::Physics& physics) {
  window_ = physics.body_id("window");
  slide_ = physics.joint_id("window_slide");
  site_ = physics.site_id(spec_.site);
  goal_site_ = physics.site_id("goal");
}

Configuration WindowTask::sample(Rng& rng) const {
  Configuration c{.object = uniform(rng, spec_.low, spec_.high)};
  c.goal = add(c.object, spec_.goal_offset);
  return c;
}

void WindowTask::place(Scene& scene, Configuration& config) const {
  set_body_position(scene, window_, config.object);
  set_site_position(scene, goal_site_, config.goal);
  set_joint(scene, slide_, spec_.start);
  scene.physics->forward();
}

Vec3 WindowTask::object_pos(const Scene& scene) const { return scene.physics->site_pos(site_); }

bool WindowTask::success(const Scene& scene, const Configuration& config) const {
  return std::abs(object_pos(scene)[0] - config.goal[0]) <= kThreshold;
}

Action WindowTask::expert(const Scene& scene, const Configuration& config) const {
  const double dir = spec_.direction;
  const Vec3 tcp = scene.embodiment->tcp(*scene.physics);
  const Vec3 site = object_pos(scene);
  const double bar_x = site[0] + dir * kSiteToBar;
  // The push target is fixed by the goal, not the handle: chasing the handle would drive the pane
  // deep into its soft end stop. Both scene sets' end stops lie within 2 cm past the target.
  const double site_target = config.goal[0] - dir * kShort;
  const double target_x = site_target + dir * (kSiteToBar - kBarRadius - kProbeHalfX);
  const double wait_x = bar_x - dir * kStandOff;
  const double behind = dir * (bar_x - tcp[0]);  // how far the tcp trails the bar
  const bool level = std::abs(tcp[2] - site[2]) < 0.025;
  if (level && std::abs(tcp[1] - site[1]) < 0.015 && behind > 0.01 && behind < 0.07) {
    return steer(scene, {target_x, site[1], site[2]}, 1.0f);
  }
  if (level && std::abs(tcp[0] - wait_x) < kTolerance && tcp[1] < site[1] + 0.01) {
    return steer(scene, {wait_x, site[1], site[2]}, 1.0f);
  }
  return steer(scene, {wait_x, site[1] - kFront, site[2]}, 1.0f);
}

}  // namespace lagea::tasks::mw

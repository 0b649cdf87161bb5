#include "tasks/metaworld/puck_task.h"

namespace lagea::tasks::mw {
namespace {

constexpr Vec3 kPuckLow = {-0.1, 0.6, 0.02};
constexpr Vec3 kPuckHigh = {0.1, 0.7, 0.02};
constexpr double kMinSeparation = 0.15;  // upstream rejection: puck-goal xy distance
// A full-force grip (ctrl 1) slowly squeezes the puck out of the upstream pads; 0.3 holds it.
constexpr float kCarryGrip = 0.3f;

}  // namespace

void PuckTask::bind(const sim::Physics& physics) {
  obj_ = physics.body_id("obj");
  joint_ = physics.joint_id("objjoint");
  goal_site_ = physics.site_id("goal");
}

Configuration PuckTask::sample(Rng& rng) const {
  Configuration c;
  do {
    c.object = uniform(rng, kPuckLow, kPuckHigh);
    c.goal = uniform(rng, goal_low_, goal_high_);
  } while (xy_distance(c.object, c.goal) < kMinSeparation);
  return c;
}

void PuckTask::place(Scene& scene, Configuration& config) const {
  set_free_position(scene, joint_, config.object);
  set_site_position(scene, goal_site_, config.goal);
  scene.physics->forward();
}

Vec3 PuckTask::object_pos(const Scene& scene) const { return scene.physics->body_pos(obj_); }

std::array<double, 4> PuckTask::object_quat(const Scene& scene) const {
  return xyzw(scene.physics->body_quat(obj_));
}

Action PuckTask::carry_expert(const Scene& scene, const Configuration& config) const {
  const sim::Physics& p = *scene.physics;
  const Vec3 tcp = scene.embodiment->tcp(p);
  const Vec3 obj = object_pos(scene);
  // Closed on the puck: the pads stop at its 4 cm width (opening ~0.5; empty and closed: 0.3).
  const bool held = scene.embodiment->grasps(p, obj_) ||
                    (scene.embodiment->opening(p) < 0.65 && distance(tcp, obj) < 0.04);
  if (held) return move(obj, config.goal, kCarryGrip);
  // The pads reach 4.5 cm below the tcp: at the lowest hand height they cover the puck.
  const bool above = xy_distance(tcp, obj) < 0.015;
  const bool low = tcp[2] - obj[2] < 0.045;
  // Keep centring while descending and closing: an off-centre grip squeezes the puck out.
  const Vec3 down = {obj[0], obj[1], obj[2] - 0.02};
  if (above && low) return move(tcp, down, 1.0f);  // close; `held` follows in a few steps
  if (!above) return move(tcp, {obj[0], obj[1], obj[2] + 0.1}, -1.0f);
  return move(tcp, down, -1.0f);
}

}  // namespace lagea::tasks::mw

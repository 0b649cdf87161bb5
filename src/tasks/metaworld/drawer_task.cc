#include "tasks/metaworld/drawer_task.h"

namespace lagea::tasks::mw {
namespace {

constexpr Vec3 kDrawerLow = {-0.1, 0.9, 0.0};
constexpr Vec3 kDrawerHigh = {0.1, 0.9, 0.0};
constexpr Vec3 kHandleOffset = {0.0, -0.16, 0.0};  // upstream: handle point from drawer_link

}  // namespace

void DrawerTask::bind(const sim::Physics& physics) {
  drawer_ = physics.body_id("drawer");
  link_ = physics.body_id("drawer_link");
  slide_ = physics.joint_id("goal_slidey");
  goal_site_ = physics.site_id("goal");
}

Configuration DrawerTask::sample(Rng& rng) const {
  Configuration c{.object = uniform(rng, kDrawerLow, kDrawerHigh)};
  c.goal = add(c.object, goal_offset_);
  return c;
}

void DrawerTask::place(Scene& scene, Configuration& config) const {
  set_body_position(scene, drawer_, config.object);
  set_site_position(scene, goal_site_, config.goal);
  set_joint(scene, slide_, start_);
  scene.physics->forward();
}

Vec3 DrawerTask::handle(const Scene& scene) const {
  return add(scene.physics->body_pos(link_), kHandleOffset);
}

Vec3 DrawerTask::object_pos(const Scene& scene) const {
  return add(handle(scene), {0.0, 0.0, z_offset_});
}

std::array<double, 4> DrawerTask::object_quat(const Scene& scene) const {
  return scene.physics->body_quat(link_);
}

}  // namespace lagea::tasks::mw

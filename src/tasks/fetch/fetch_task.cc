#include "tasks/fetch/fetch_task.h"

#include <algorithm>
#include <cmath>

namespace lagea::tasks::fetch {
namespace {

constexpr double kMinObjectOffset = 0.1;  // upstream: the object starts this far from the gripper
constexpr double kMaxLift = 0.45;         // upstream: goals in the air rise up to this much

// Moves site `site` so that it is at world position `world` (its body is not rotated).
void set_site_world_position(Scene& scene, int site, const Vec3& world) {
  const double* now = scene.physics->data()->site_xpos + 3 * site;
  const double* local = scene.model->site_pos + 3 * site;
  set_site_position(scene, site,
                    {world[0] - (now[0] - local[0]), world[1] - (now[1] - local[1]),
                     world[2] - (now[2] - local[2])});
}

}  // namespace

TaskInfo::Qpos initial_qpos(double base_x, std::optional<Vec3> object) {
  TaskInfo::Qpos q = {
      {"robot0:slide0", {base_x}}, {"robot0:slide1", {0.48}}, {"robot0:slide2", {0.0}}};
  if (object)
    q.push_back({"object0:joint", {(*object)[0], (*object)[1], (*object)[2], 1, 0, 0, 0}});
  return q;
}

void FetchTask::bind(const sim::Physics& physics) {
  target_ = physics.site_id("target0");
  if (!has_object()) return;
  object_body_ = physics.body_id("object0");
  object_joint_ = physics.joint_id("object0:joint");
  object_site_ = physics.site_id("object0");
}

Configuration FetchTask::sample(Rng& rng) const {
  Configuration c;
  if (has_object()) {
    const double r = sampling_.object_range;
    while (std::hypot(c.object[0], c.object[1]) < kMinObjectOffset) {
      c.object = {rng.uniform(-r, r), rng.uniform(-r, r), 0};
    }
  }
  const double t = sampling_.target_range;
  c.extra = add(uniform(rng, {-t, -t, -t}, {t, t, t}), sampling_.target_offset);
  if (has_object()) {
    c.extra[2] = 0;
    if (sampling_.target_in_air && rng.uniform(0, 1) < 0.5) c.extra[2] = rng.uniform(0, kMaxLift);
  }
  return c;
}

void FetchTask::place(Scene& scene, Configuration& config) const {
  // After the robot's set-up the grip is at upstream's initial_gripper_xpos, and the object rests
  // at its parked height (upstream's height_offset).
  const Vec3 grip = scene.embodiment->tcp(*scene.physics);
  config.goal = add(grip, config.extra);
  if (has_object()) {
    const Vec3 rest = object_pos(scene);
    set_free_position(scene, object_joint_,
                      {grip[0] + config.object[0], grip[1] + config.object[1], rest[2]});
    config.goal[2] = rest[2] + config.extra[2];
  }
  scene.physics->forward();
  set_site_world_position(scene, target_, config.goal);
  scene.physics->forward();
}

Vec3 FetchTask::object_pos(const Scene& scene) const {
  if (!has_object()) return scene.embodiment->tcp(*scene.physics);
  return scene.physics->site_pos(object_site_);
}

Vec3 FetchTask::object_velocity(const Scene& scene) const {
  const double* v = scene.physics->data()->qvel + scene.model->jnt_dofadr[object_joint_];
  return {v[0], v[1], v[2]};
}

std::array<double, 4> FetchTask::object_quat(const Scene& scene) const {
  if (!has_object()) return {1, 0, 0, 0};
  return site_quat(*scene.physics, object_site_);
}

bool FetchTask::success(const Scene& scene, const Configuration& config) const {
  return distance(object_pos(scene), config.goal) < kSuccessDistance;
}

double FetchTask::dense_reward(const Scene& scene, const Configuration& config) const {
  if (success(scene, config)) return 1.0;
  return 1.0 - std::tanh(distance(object_pos(scene), config.goal) / 0.1);
}

bool FetchTask::pose_goal(Scene& scene, const Configuration& config) const {
  if (!has_object()) return false;
  set_free_position(scene, object_joint_, config.goal);
  scene.physics->forward();
  return true;
}

}  // namespace lagea::tasks::fetch

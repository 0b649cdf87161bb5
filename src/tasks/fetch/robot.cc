#include "tasks/fetch/robot.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "tasks/fetch/common.h"
#include "tasks/scene_math.h"
#include "tasks/task.h"

namespace lagea::tasks::fetch {
namespace {

// Upstream set-up: 10 env steps with the mocap at the gripper's start.
constexpr int kSetUpSteps = 10;
// Upstream's gripper orientation (w, x, y, z) = (1, 0, 1, 0), normalised: fingers pointing down.
constexpr double kHalfSqrt2 = 0.70710678118654752;
constexpr double kDown[4] = {kHalfSqrt2, 0, kHalfSqrt2, 0};
constexpr double kFingerRange = 0.05;  // each finger slides 0..5 cm

// Observation slots with an object (upstream's `observation`, 25 values, then the goal 25:28):
// grip 0:3, object 3:6, object - grip 6:9, fingers 9:11, object euler 11:14, object velocity
// relative to the grip 14:17, object angular velocity 17:20, grip velocity 20:23, finger
// velocities 23:25. Reach has no object slots: grip 0:3, fingers 3:5, grip velocity 5:8, finger
// velocities 8:10, goal 10:13. Velocities are per env step (x 0.04 s), as upstream.

int weld_to_mocap(const sim::Physics& physics, int gripper) {
  const int weld = find_weld(physics, physics.body_id("robot0:mocap"), gripper);
  if (weld < 0)
    fail("the scene has no weld between bodies 'robot0:mocap' and 'robot0:gripper_link'");
  return weld;
}

int actuator_of(const mjModel* m, int joint) {
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == joint) return a;
  }
  return -1;
}

// Upstream's rotations.mat2euler of a row-major rotation matrix.
Vec3 mat2euler(const double* r) {
  const double cy = std::sqrt(r[8] * r[8] + r[5] * r[5]);
  if (cy > 4 * 2.220446049250313e-16) {
    return {-std::atan2(r[5], r[8]), -std::atan2(-r[2], cy), -std::atan2(r[1], r[0])};
  }
  return {0.0, -std::atan2(-r[2], cy), -std::atan2(-r[3], r[4])};
}

// Linear and angular velocity of a site in world coordinates (upstream's jacobian times qvel).
std::pair<Vec3, Vec3> site_velocity(const sim::Physics& physics, int site) {
  const mjModel* m = physics.model();
  const mjData* d = physics.data();
  std::vector<double> jacp(3 * m->nv), jacr(3 * m->nv);
  mj_jacSite(m, d, jacp.data(), jacr.data(), site);
  Vec3 lin{}, ang{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < m->nv; ++j) {
      lin[i] += jacp[i * m->nv + j] * d->qvel[j];
      ang[i] += jacr[i * m->nv + j] * d->qvel[j];
    }
  }
  return {lin, ang};
}

template <class T>
std::vector<double> copied(const T* from, int n) {
  return std::vector<double>(from, from + n);
}

}  // namespace

Robot::Robot(const sim::Physics& physics, mjModel* model)
    : mocap_(physics.mocap_id("robot0:mocap")),
      gripper_(physics.body_id("robot0:gripper_link")),
      grip_(physics.site_id("robot0:grip")),
      weld_(weld_to_mocap(physics, gripper_)),
      fingers_{physics.joint_id("robot0:r_gripper_finger_joint"),
               physics.joint_id("robot0:l_gripper_finger_joint")},
      finger_bodies_{physics.body_id("robot0:r_gripper_finger_link"),
                     physics.body_id("robot0:l_gripper_finger_link")} {
  const mjModel* m = physics.model();
  for (int k = 0; k < 2; ++k) actuators_[k] = actuator_of(m, fingers_[k]);
  if ((actuators_[0] < 0) != (actuators_[1] < 0)) {
    fail("the scene drives only one of the two finger joints");
  }
  if (physics.has(mjOBJ_SITE, "object0")) object_site_ = physics.site_id("object0");
  make_weld_exact(model, weld_);
}

void Robot::set_up(sim::Physics& physics, const TaskInfo& task, int substeps) const {
  const mjModel* m = physics.model();
  mjData* d = physics.data();
  for (const auto& [joint, values] : task.initial_qpos) {
    const int j = physics.joint_id(joint);
    const int n = (j + 1 < m->njnt ? m->jnt_qposadr[j + 1] : m->nq) - m->jnt_qposadr[j];
    if (std::ssize(values) != n) {
      fail("task {}: joint '{}' takes {} qpos values, not {}", task.name, joint, n, values.size());
    }
    std::copy(values.begin(), values.end(), d->qpos + m->jnt_qposadr[j]);
  }
  physics.forward();
  const Vec3 target = add(tcp(physics), task.hand_init_pos);
  std::copy(target.begin(), target.end(), d->mocap_pos + 3 * mocap_);
  std::copy(std::begin(kDown), std::end(kDown), d->mocap_quat + 4 * mocap_);
  for (int i = 0; i < kSetUpSteps && !physics.diverged(); ++i) physics.step(substeps);
}

void Robot::reset(sim::Physics& physics, const TaskInfo& task, int substeps) {
  const mjModel* m = physics.model();
  mjData* d = physics.data();
  step_seconds_ = substeps * m->opt.timestep;
  if (!start_) {
    set_up(physics, task, substeps);
    if (physics.diverged()) return;
    start_ = Start{copied(d->qpos, m->nq),
                   copied(d->qvel, m->nv),
                   copied(d->act, m->na),
                   copied(d->mocap_pos, 3 * m->nmocap),
                   copied(d->mocap_quat, 4 * m->nmocap),
                   copied(d->qacc_warmstart, m->nv)};
  }
  std::copy(start_->qpos.begin(), start_->qpos.end(), d->qpos);
  std::copy(start_->qvel.begin(), start_->qvel.end(), d->qvel);
  std::copy(start_->act.begin(), start_->act.end(), d->act);
  std::copy(start_->mocap_pos.begin(), start_->mocap_pos.end(), d->mocap_pos);
  std::copy(start_->mocap_quat.begin(), start_->mocap_quat.end(), d->mocap_quat);
  std::copy(start_->qacc_warmstart.begin(), start_->qacc_warmstart.end(), d->qacc_warmstart);
  d->time = 0;  // the episode's clock: tasks read the elapsed steps off it (fetch::elapsed_steps)
  physics.forward();
}

void Robot::act(sim::Physics& physics, std::span<const float> action) {
  mjData* d = physics.data();
  const double* at = d->xpos + 3 * gripper_;
  const double* turn = d->xquat + 4 * gripper_;
  double* mocap = d->mocap_pos + 3 * mocap_;
  for (int i = 0; i < 3; ++i) {
    mocap[i] = at[i] + kActionScale * std::clamp(static_cast<double>(action[i]), -1.0, 1.0);
  }
  // Upstream adds (1, 0, 1, 0) to the gripper's quaternion: a pull back toward pointing down.
  double* q = d->mocap_quat + 4 * mocap_;
  for (int i = 0; i < 4; ++i) q[i] = turn[i] + (i % 2 == 0 ? 1.0 : 0.0);
  mju_normalize4(q);
  if (actuators_[0] < 0) return;
  const double fingers = std::clamp(static_cast<double>(action[3]), -1.0, 1.0);
  for (int k = 0; k < 2; ++k) {
    d->ctrl[actuators_[k]] = physics.joint_qpos(fingers_[k]) + fingers;
  }
}

void Robot::after_step(sim::Physics& physics) {
  if (actuators_[0] >= 0) return;
  for (int k = 0; k < 2; ++k) physics.joint_qpos(fingers_[k]) = 0;
  physics.forward();
}

void Robot::observe(const Task&, const Scene& scene, const Configuration& config,
                    bool goal_observable, bool, std::span<float> obs) {
  const sim::Physics& p = *scene.physics;
  const mjModel* m = p.model();
  const mjData* d = p.data();
  const double dt = step_seconds_;
  std::vector<double> o;
  const Vec3 grip = tcp(p);
  const Vec3 grip_velocity = scale(site_velocity(p, grip_).first, dt);
  o.insert(o.end(), grip.begin(), grip.end());
  if (object_site_ >= 0) {
    const Vec3 object = p.site_pos(object_site_);
    const auto [lin, ang] = site_velocity(p, object_site_);
    const Vec3 rel = sub(object, grip), euler = mat2euler(d->site_xmat + 9 * object_site_);
    const Vec3 rel_velocity = sub(scale(lin, dt), grip_velocity), spin = scale(ang, dt);
    for (const Vec3* v : {&object, &rel}) o.insert(o.end(), v->begin(), v->end());
    for (int k = 0; k < 2; ++k) o.push_back(d->qpos[m->jnt_qposadr[fingers_[k]]]);
    for (const Vec3* v : {&euler, &rel_velocity, &spin}) o.insert(o.end(), v->begin(), v->end());
  } else {
    for (int k = 0; k < 2; ++k) o.push_back(d->qpos[m->jnt_qposadr[fingers_[k]]]);
  }
  o.insert(o.end(), grip_velocity.begin(), grip_velocity.end());
  for (int k = 0; k < 2; ++k) o.push_back(d->qvel[m->jnt_dofadr[fingers_[k]]] * dt);
  for (int i = 0; i < 3; ++i) o.push_back(goal_observable ? config.goal[i] : 0.0);
  LAGEA_CHECK(o.size() == obs.size());
  std::transform(o.begin(), o.end(), obs.begin(), [](double v) { return static_cast<float>(v); });
}

Vec3 Robot::hand_target(const sim::Physics& physics) const {
  const double* m = physics.data()->mocap_pos + 3 * mocap_;
  return {m[0], m[1], m[2]};
}

double Robot::opening(const sim::Physics& physics) const {
  const mjData* d = physics.data();
  const mjModel* m = physics.model();
  double sum = 0;
  for (int k = 0; k < 2; ++k) sum += d->qpos[m->jnt_qposadr[fingers_[k]]];
  return std::clamp(sum / (2 * kFingerRange), 0.0, 1.0);
}

bool Robot::grasps(const sim::Physics& physics, int body) const {
  return body >= 0 && touching(physics, finger_bodies_[0], body) &&
         touching(physics, finger_bodies_[1], body);
}

std::unique_ptr<Embodiment> make_robot(sim::Physics& physics, mjModel* model) {
  return std::make_unique<Robot>(physics, model);
}

}  // namespace lagea::tasks::fetch

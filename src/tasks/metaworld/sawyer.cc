#include "tasks/metaworld/sawyer.h"

#include <algorithm>

#include "tasks/metaworld/common.h"

namespace lagea::tasks::mw {
namespace {

// Upstream hand reset: 50 x (mocap to the start, one env step) with the gripper open.
constexpr int kHandResetIterations = 50;
// Mocap orientation (w, x, y, z) = normalised (1, 0, 1, 0): fingers pointing down.
constexpr double kHalfSqrt2 = 0.70710678118654752;
constexpr double kMocapQuat[4] = {kHalfSqrt2, 0, kHalfSqrt2, 0};
// Observation: slots 0:18 are this frame (hand 0:3, finger opening 3, object position 4:7,
// object quaternion 7:11, a second object's 11:18, always zero here), 18:36 the previous frame,
// 36:39 the goal (zero when hidden).
constexpr int kFrame = 18;
constexpr int kGoal = 36;

}  // namespace

Sawyer::Sawyer(const sim::Physics& physics, mjModel* model) : gripper_(physics) {
  make_weld_exact(model, gripper_.weld());
}

void Sawyer::hold_orientation(sim::Physics& physics) const {
  std::copy(std::begin(kMocapQuat), std::end(kMocapQuat),
            physics.data()->mocap_quat + 4 * gripper_.mocap());
}

void Sawyer::reset(sim::Physics& physics, const TaskInfo& task, int substeps) {
  mjData* d = physics.data();
  const auto& start = task.hand_init_pos;
  for (int i = 0; i < kHandResetIterations && !physics.diverged(); ++i) {
    std::copy(start.begin(), start.end(), d->mocap_pos + 3 * gripper_.mocap());
    hold_orientation(physics);
    d->ctrl[gripper_.right_actuator()] = -1;
    d->ctrl[gripper_.left_actuator()] = 1;
    physics.step(substeps);
  }
}

void Sawyer::act(sim::Physics& physics, std::span<const float> action) {
  mjData* d = physics.data();
  double* mocap = d->mocap_pos + 3 * gripper_.mocap();
  for (int i = 0; i < 3; ++i) {
    const double delta = std::clamp(static_cast<double>(action[i]), -1.0, 1.0) / 100.0;
    mocap[i] = std::clamp(mocap[i] + delta, kHandLow[i], kHandHigh[i]);
  }
  hold_orientation(physics);
  const double grip = std::clamp(static_cast<double>(action[3]), -1.0, 1.0);
  d->ctrl[gripper_.right_actuator()] = grip;
  d->ctrl[gripper_.left_actuator()] = -grip;
}

void Sawyer::observe(const Task& task, const Scene& scene, const Configuration& config,
                     bool goal_observable, bool first, std::span<float> obs) {
  std::fill(obs.begin(), obs.end(), 0.0f);
  const sim::Physics& p = *scene.physics;
  const Vec3 hand = gripper_.hand(p);
  for (int i = 0; i < 3; ++i) obs[i] = static_cast<float>(hand[i]);
  obs[3] = static_cast<float>(gripper_.opening(p));
  const Vec3 object = task.object_pos(scene);
  for (int i = 0; i < 3; ++i) obs[4 + i] = static_cast<float>(object[i]);
  const auto quat = task.object_quat(scene);  // already in the task's upstream order
  for (int i = 0; i < 4; ++i) obs[7 + i] = static_cast<float>(quat[i]);
  // at reset the previous-frame block equals the current frame
  if (first) std::copy(obs.begin(), obs.begin() + kFrame, previous_.begin());
  std::copy(previous_.begin(), previous_.end(), obs.begin() + kFrame);
  std::copy(obs.begin(), obs.begin() + kFrame, previous_.begin());
  if (goal_observable) {
    for (int i = 0; i < 3; ++i) obs[kGoal + i] = static_cast<float>(config.goal[i]);
  }
}

Vec3 Sawyer::hand_target(const sim::Physics& physics) const {
  const double* m = physics.data()->mocap_pos + 3 * gripper_.mocap();
  return {m[0], m[1], m[2]};
}

std::unique_ptr<Embodiment> make_sawyer(sim::Physics& physics, mjModel* model) {
  return std::make_unique<Sawyer>(physics, model);
}

}  // namespace lagea::tasks::mw

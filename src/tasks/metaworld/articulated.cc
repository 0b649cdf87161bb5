#include "tasks/metaworld/articulated.h"

namespace lagea::tasks::mw {
namespace {

// Fraction of the remaining mocap error closed per step (saturating at 1 cm per step).
constexpr double kSteerGain = 20.0;
// How close over the spot (in xy) the tcp must be before it drops.
constexpr double kOverTolerance = 0.012;

}  // namespace

void set_joint(Scene& scene, int joint, double qpos) {
  mjData* d = scene.physics->data();
  d->qpos[scene.model->jnt_qposadr[joint]] = qpos;
  d->qvel[scene.model->jnt_dofadr[joint]] = 0;
}

Action steer(const Scene& scene, const Vec3& tcp_target, float grip) {
  const sim::Physics& p = *scene.physics;
  const Vec3 mocap = scene.embodiment->hand_target(p);
  // Where the mocap must be for the tcp to reach the target: the hand-to-tcp offset stays.
  const Vec3 offset = sub(scene.embodiment->hand(p), scene.embodiment->tcp(p));
  Vec3 goal = add(tcp_target, offset);
  for (int i = 0; i < 3; ++i) goal[i] = std::clamp(goal[i], kHandLow[i], kHandHigh[i]);
  return move(mocap, goal, grip, kSteerGain);
}

Action descend_onto(const Scene& scene, const Vec3& spot, double hover, float grip) {
  const Vec3 tcp = scene.embodiment->tcp(*scene.physics);
  const Vec3 above = {spot[0], spot[1], spot[2] + hover};
  if (xy_distance(tcp, above) < kOverTolerance) return steer(scene, spot, grip);
  if (tcp[2] < above[2] - 0.03) return steer(scene, {tcp[0], tcp[1], above[2]}, grip);
  return steer(scene, above, grip);
}

}  // namespace lagea::tasks::mw

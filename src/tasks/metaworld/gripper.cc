#include "tasks/metaworld/gripper.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "tasks/scene_math.h"

namespace lagea::tasks::mw {
namespace {

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

int finger_actuator(const sim::Physics& physics, const char* joint) {
  const mjModel* m = physics.model();
  const int j = physics.joint_id(joint);
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == j) return a;
  }
  fail("the scene has no actuator driving finger joint '{}'", joint);
}

}  // namespace

Gripper::Gripper(const sim::Physics& physics)
    : hand_(physics.body_id("hand")),
      mocap_(physics.mocap_id("mocap")),
      weld_(-1),
      right_pad_(physics.body_id("rightpad")),
      left_pad_(physics.body_id("leftpad")),
      right_act_(finger_actuator(physics, "r_close")),
      left_act_(finger_actuator(physics, "l_close")) {
  weld_ = find_weld(physics, physics.body_id("mocap"), hand_);
  if (weld_ < 0) fail("the scene has no weld between bodies 'mocap' and 'hand'");
  // Meta-World v2 scenes name the finger bodies rightclaw/leftclaw; older ones only have sites.
  finger_is_site_ = !physics.has(mjOBJ_BODY, "rightclaw");
  right_finger_ =
      finger_is_site_ ? physics.site_id("rightEndEffector") : physics.body_id("rightclaw");
  left_finger_ = finger_is_site_ ? physics.site_id("leftEndEffector") : physics.body_id("leftclaw");
}

std::array<double, 3> Gripper::hand(const sim::Physics& physics) const {
  return physics.body_pos(hand_);
}

std::array<double, 3> Gripper::tcp(const sim::Physics& physics) const {
  auto r = physics.body_pos(right_pad_);
  auto l = physics.body_pos(left_pad_);
  return {(r[0] + l[0]) / 2, (r[1] + l[1]) / 2, (r[2] + l[2]) / 2};
}

double Gripper::opening(const sim::Physics& physics) const {
  auto r = finger_is_site_ ? physics.site_pos(right_finger_) : physics.body_pos(right_finger_);
  auto l = finger_is_site_ ? physics.site_pos(left_finger_) : physics.body_pos(left_finger_);
  return std::clamp(distance(r, l) / 0.1, 0.0, 1.0);
}

bool Gripper::grasps(const sim::Physics& physics, int body) const {
  return body >= 0 && touching(physics, right_pad_, body) && touching(physics, left_pad_, body);
}

}  // namespace lagea::tasks::mw

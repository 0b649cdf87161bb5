// Scripted pick-and-place episodes with known answers, for critic and pipeline tests: the hand
// flies above the object, descends, closes, carries it to a target point and holds it there.
#pragma once

#include "feedback/episode_record.h"

namespace lagea::feedback::testing {

struct ScriptOptions {
  bool close_gripper = true;   // false: the gripper never closes (expected failed_grasp)
  bool side_approach = false;  // come in horizontally at object height
  int slip_at = -1;            // >= 0: the object falls out of the gripper at this step
  Vec3 target_offset{};        // carry the object to goal + offset (beside the goal: drift)
};

inline constexpr int kLength = 200;
inline constexpr int kCloseStep = 60;  // the gripper closes here
inline constexpr double kSuccessRadius = 0.05;

inline Vec3 lerp(const Vec3& a, const Vec3& b, double s) {
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])};
}

inline EpisodeRecord pick_place(const ScriptOptions& o = {}) {
  EpisodeRecord r;
  r.task = "pick-place-v2";
  r.instruction = "Pick up the puck and place it at the target.";
  r.needs_grasp = true;
  const Vec3 start_hand{0.0, 0.45, 0.20};
  const Vec3 object0{0.0, 0.65, 0.02};
  const Vec3 goal{0.10, 0.80, 0.20};
  const Vec3 above{object0[0], object0[1], 0.15};
  const Vec3 side{object0[0], object0[1] - 0.12, object0[2]};
  const Vec3 target{goal[0] + o.target_offset[0], goal[1] + o.target_offset[1],
                    goal[2] + o.target_offset[2]};
  Vec3 object = object0;
  bool held = false;
  for (int t = 0; t < kLength; ++t) {
    StepState s;
    s.goal = goal;
    if (o.side_approach) {
      s.tcp = t < 40 ? lerp(start_hand, side, t / 40.0)
                     : lerp(side, object0, std::min(1.0, (t - 40) / 18.0));
      s.tcp[1] -= 0.03;  // closes just in front of the puck, never around it
    } else {
      s.tcp = t < 40 ? lerp(start_hand, above, t / 40.0)
                     : lerp(above, object0, std::min(1.0, (t - 40) / 18.0));
    }
    if (t >= 70) s.tcp = lerp(object0, target, std::min(1.0, (t - 70) / 80.0));
    bool closed = o.close_gripper && t >= kCloseStep;
    s.finger_opening = closed ? 0.45 : 1.0;
    if (closed && t == kCloseStep && !o.side_approach) held = true;
    if (o.slip_at >= 0 && t >= o.slip_at) held = false;
    if (held)
      object = s.tcp;
    else if (object[2] > object0[2])
      object[2] = std::max(object0[2], object[2] - 0.02);
    s.object = object;
    s.hand = {s.tcp[0], s.tcp[1], s.tcp[2] + 0.05};
    s.object_grasped = held;
    s.num_contacts = 1 + (held ? 2 : 0);
    double d = std::hypot(object[0] - goal[0], object[1] - goal[1], object[2] - goal[2]);
    s.success = d < kSuccessRadius;
    r.success = r.success || s.success;
    r.steps.push_back(s);
  }
  return r;
}

}  // namespace lagea::feedback::testing

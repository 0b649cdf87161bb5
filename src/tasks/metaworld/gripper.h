// The floating two-finger gripper every Meta-World scene has (ours: primitives; upstream: the
// Sawyer arm's hand), found by the upstream names. Reads the privileged state the Sawyer
// embodiment answers with: hand, tool centre point, finger opening, pad contacts.
#pragma once

#include <array>

#include "sim/physics.h"

namespace lagea::tasks::mw {

class Gripper {
 public:
  // Throws lagea::Error naming the first missing element.
  explicit Gripper(const sim::Physics& physics);

  // `hand` body position (observation slots 0:3).
  std::array<double, 3> hand(const sim::Physics& physics) const;
  // Midpoint of the finger pads `rightpad`/`leftpad`.
  std::array<double, 3> tcp(const sim::Physics& physics) const;
  // clip(|right finger - left finger| / 0.1, 0, 1): 1 open, about 0.3 fully closed.
  double opening(const sim::Physics& physics) const;
  // Whether both pads touch a geom of `body` (-1: never).
  bool grasps(const sim::Physics& physics, int body) const;

  int mocap() const { return mocap_; }  // index into mjData::mocap_pos
  int weld() const { return weld_; }    // equality id of the hand-mocap weld
  int right_actuator() const { return right_act_; }
  int left_actuator() const { return left_act_; }

 private:
  int hand_, mocap_, weld_;
  int right_pad_, left_pad_;
  int right_finger_, left_finger_;  // bodies (claws) or sites (older scenes), see finger_is_site_
  bool finger_is_site_ = false;
  int right_act_, left_act_;
};

}  // namespace lagea::tasks::mw

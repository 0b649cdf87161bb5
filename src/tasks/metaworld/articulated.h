// What the articulated tasks (door, drawer, window) share: setting a joint's position at reset,
// and the expert's way of moving. Their experts push or pull against end stops, so they steer the
// mocap rather than the hand: the command is bounded by where the tool centre point should be, and
// a blocked hand never winds the mocap up into a huge weld force.
#pragma once

#include "tasks/metaworld/common.h"

namespace lagea::tasks::mw {

// Sets a hinge or slide joint's position and zeroes its velocity.
void set_joint(Scene& scene, int joint, double qpos);

// Moves the mocap so that the tool centre point heads for `tcp_target` (clipped to the hand box),
// with gripper command `grip` (+1 closes).
Action steer(const Scene& scene, const Vec3& tcp_target, float grip);

// Approaches `spot` from `hover` above it: rises first when low and away, moves over it, then
// drops onto it (each call returns the action of the phase the tcp is in).
Action descend_onto(const Scene& scene, const Vec3& spot, double hover, float grip);

// A closed gripper is a probe about 3 x 3.6 cm (x by y) centred on the tcp: half its x extent.
inline constexpr double kProbeHalfX = 0.015;

}  // namespace lagea::tasks::mw

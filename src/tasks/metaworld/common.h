// What the Meta-World task files share beyond tasks/scene_math.h: the quaternion order upstream
// observes, the proportional moves the experts are made of, and the hand box.
#pragma once

#include <algorithm>
#include <cmath>

#include "tasks/scene_math.h"

namespace lagea::tasks::mw {

using tasks::add;
using tasks::distance;
using tasks::norm;
using tasks::set_body_position;
using tasks::set_free_position;
using tasks::set_site_position;
using tasks::site_quat;
using tasks::sub;
using tasks::uniform;
using tasks::xy_distance;

// MuJoCo's (w, x, y, z) reordered to (x, y, z, w), as scipy's as_quat() returns it.
inline std::array<double, 4> xyzw(const std::array<double, 4>& wxyz) {
  return {wxyz[1], wxyz[2], wxyz[3], wxyz[0]};
}

// Proportional move of point `from` toward `to` (the action moves the mocap 1 cm per unit), and
// the gripper command (+1 closes).
Action move(const Vec3& from, const Vec3& to, float grip, double gain = 10.0);

// The family name every Meta-World TaskInfo carries.
inline constexpr const char* kFamily = "metaworld";

// The hand-box limits upstream clips the mocap to; experts aim inside them.
inline constexpr Vec3 kHandLow = {-0.5, 0.40, 0.05};
inline constexpr Vec3 kHandHigh = {0.5, 1.0, 0.5};

}  // namespace lagea::tasks::mw

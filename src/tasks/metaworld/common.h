// Small helpers the Meta-World task files share: vector arithmetic, sampling from the upstream
// boxes, writing a configuration into a scene, and the proportional moves the experts are made of.
#pragma once

#include <algorithm>
#include <cmath>

#include "tasks/task.h"

namespace lagea::tasks::mw {

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
inline double distance(const Vec3& a, const Vec3& b) { return norm(sub(a, b)); }
inline double xy_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

// Uniform in the box lo..hi, one draw per axis in x, y, z order (the upstream order).
inline Vec3 uniform(Rng& rng, const Vec3& lo, const Vec3& hi) {
  Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = rng.uniform(lo[i], hi[i]);
  return v;
}

// MuJoCo's (w, x, y, z) reordered to (x, y, z, w), as scipy's as_quat() returns it.
inline std::array<double, 4> xyzw(const std::array<double, 4>& wxyz) {
  return {wxyz[1], wxyz[2], wxyz[3], wxyz[0]};
}
std::array<double, 4> site_quat(const sim::Physics& physics, int site);  // (w, x, y, z)

// Puts a free joint's body at `pos` (orientation and velocity as at reset), as upstream's
// _set_obj_xyz does.
void set_free_position(Scene& scene, int joint, const Vec3& pos);
// Moves a fixed body (world child) or a world site in the environment's model copy.
void set_body_position(Scene& scene, int body, const Vec3& pos);
void set_site_position(Scene& scene, int site, const Vec3& pos);

// Proportional move of point `from` toward `to` (the action moves the mocap 1 cm per unit), and
// the gripper command (+1 closes).
Action move(const Vec3& from, const Vec3& to, float grip, double gain = 10.0);

// The family name every Meta-World TaskInfo carries.
inline constexpr const char* kFamily = "metaworld";

// The hand-box limits upstream clips the mocap to; experts aim inside them.
inline constexpr Vec3 kHandLow = {-0.5, 0.40, 0.05};
inline constexpr Vec3 kHandHigh = {0.5, 1.0, 0.5};

}  // namespace lagea::tasks::mw

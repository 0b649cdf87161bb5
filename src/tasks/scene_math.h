// What every family's task files share: vector arithmetic on Vec3, uniform draws in a box,
// writing a configuration into a scene (free-joint positions, fixture and site poses), and the
// mocap weld and contact look-ups robots are made of.
#pragma once

#include <cmath>

#include "tasks/task.h"

namespace lagea::tasks {

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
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

std::array<double, 4> site_quat(const sim::Physics& physics, int site);  // (w, x, y, z)

// Puts a free joint's body at `pos` (orientation and velocity as at reset), as upstream's
// _set_obj_xyz does.
void set_free_position(Scene& scene, int joint, const Vec3& pos);
// Moves a fixed body (world child) or a site in the environment's model copy; the site's
// position is relative to its body, as in the scene file.
void set_body_position(Scene& scene, int body, const Vec3& pos);
void set_site_position(Scene& scene, int site, const Vec3& pos);

// The weld equality between bodies `a` and `b` (either order), -1 if there is none.
int find_weld(const sim::Physics& physics, int a, int b);
// On MuJoCo 2.2.2 a weld's relative pose defaults to the scene's initial offset between its
// bodies; Meta-World and Fetch want the second body exactly at the first (benchmarks.md).
void make_weld_exact(mjModel* model, int weld);
// Whether any geom of body `a` touches one of body `b` in the current contacts.
bool touching(const sim::Physics& physics, int a, int b);

}  // namespace lagea::tasks

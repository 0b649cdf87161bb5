#include "tasks/metaworld/common.h"

namespace lagea::tasks::mw {

std::array<double, 4> site_quat(const sim::Physics& physics, int site) {
  std::array<double, 4> q;
  mju_mat2Quat(q.data(), physics.data()->site_xmat + 9 * site);
  return q;
}

void set_free_position(Scene& scene, int joint, const Vec3& pos) {
  const mjModel* m = scene.model;
  mjData* d = scene.physics->data();
  double* qpos = d->qpos + m->jnt_qposadr[joint];
  for (int i = 0; i < 3; ++i) qpos[i] = pos[i];
  for (int i = 0; i < 6; ++i) d->qvel[m->jnt_dofadr[joint] + i] = 0;
}

void set_body_position(Scene& scene, int body, const Vec3& pos) {
  for (int i = 0; i < 3; ++i) scene.model->body_pos[3 * body + i] = pos[i];
}

void set_site_position(Scene& scene, int site, const Vec3& pos) {
  for (int i = 0; i < 3; ++i) scene.model->site_pos[3 * site + i] = pos[i];
}

Action move(const Vec3& from, const Vec3& to, float grip, double gain) {
  Action a(4);
  for (int i = 0; i < 3; ++i) {
    a[i] = static_cast<float>(std::clamp(gain * (to[i] - from[i]), -1.0, 1.0));
  }
  a[3] = grip;
  return a;
}

}  // namespace lagea::tasks::mw

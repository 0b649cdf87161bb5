#include "tasks/scene_math.h"

#include <algorithm>
#include <iterator>

namespace lagea::tasks {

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

int find_weld(const sim::Physics& physics, int a, int b) {
  const mjModel* m = physics.model();
  for (int e = 0; e < m->neq; ++e) {
    const bool links = (m->eq_obj1id[e] == a && m->eq_obj2id[e] == b) ||
                       (m->eq_obj1id[e] == b && m->eq_obj2id[e] == a);
    if (m->eq_type[e] == mjEQ_WELD && links) return e;
  }
  return -1;
}

void make_weld_exact(mjModel* model, int weld) {
  static constexpr double kIdentity[mjNEQDATA] = {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1};
  std::copy(std::begin(kIdentity), std::end(kIdentity), model->eq_data + mjNEQDATA * weld);
}

bool touching(const sim::Physics& physics, int a, int b) {
  const mjModel* m = physics.model();
  const mjData* d = physics.data();
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1];
    const int b2 = m->geom_bodyid[d->contact[c].geom2];
    if ((b1 == a && b2 == b) || (b1 == b && b2 == a)) return true;
  }
  return false;
}

}  // namespace lagea::tasks

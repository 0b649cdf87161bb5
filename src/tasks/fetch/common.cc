#include "tasks/fetch/common.h"

#include <algorithm>
#include <cmath>

namespace lagea::tasks::fetch {

Action move(const Vec3& from, const Vec3& to, float fingers, double gain) {
  Action a(4);
  for (int i = 0; i < 3; ++i) {
    a[i] = static_cast<float>(std::clamp(gain * (to[i] - from[i]) / kActionScale, -1.0, 1.0));
  }
  a[3] = fingers;
  return a;
}

int elapsed_steps(const Scene& scene) {
  const double step_seconds = kSubsteps * scene.model->opt.timestep;
  return static_cast<int>(std::lround(scene.physics->data()->time / step_seconds));
}

}  // namespace lagea::tasks::fetch

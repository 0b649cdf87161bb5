#include "tasks/metaworld/common.h"

namespace lagea::tasks::mw {

Action move(const Vec3& from, const Vec3& to, float grip, double gain) {
  Action a(4);
  for (int i = 0; i < 3; ++i) {
    a[i] = static_cast<float>(std::clamp(gain * (to[i] - from[i]), -1.0, 1.0));
  }
  a[3] = grip;
  return a;
}

}  // namespace lagea::tasks::mw

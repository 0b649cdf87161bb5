#include "tasks/task.h"

#include <cmath>

#include "tasks/scene_math.h"

namespace lagea::tasks {

// Each half is 1 - tanh(d / 0.1): 0.24 at 10 cm, still rising at 30 cm. For tasks whose object
// is a handle or a button (door, drawer, window, button), the object term is how far the task
// has moved it toward its goal position.
double Task::dense_reward(const Scene& scene, const Configuration& config) const {
  if (success(scene, config)) return 1.0;
  const Vec3 object = object_pos(scene);
  const double reach =
      1.0 - std::tanh(distance(scene.embodiment->tcp(*scene.physics), object) / 0.1);
  const double bring = 1.0 - std::tanh(distance(object, config.goal) / 0.1);
  return 0.5 * reach + 0.5 * bring;
}

}  // namespace lagea::tasks

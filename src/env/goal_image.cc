#include "env/goal_image.h"

#include <algorithm>

#include "core/error.h"

namespace lagea::env {

GoalImage goal_image(const EnvConfig& config, const std::string& camera, int width, int height) {
  Environment env(config);
  Step step = env.reset(static_cast<uint64_t>(config.seed));
  for (int t = 1; t <= env.horizon() && !step.truncated; ++t) {
    step = env.step(env.expert_action());
    if (step.info.success) return {env.render(camera, width, height), t};
  }
  env.reset(static_cast<uint64_t>(config.seed));
  if (env.pose_goal()) return {env.render(camera, width, height), 0};
  fail("the expert did not reach success on {} (variant {}, seed {}) within {} steps{}",
       env.task().name, env.goal_observable() ? "random" : "fixed", config.seed, env.horizon(),
       step.diverged ? " (the simulation diverged)" : "");
}

render::Image tile(const std::vector<render::Image>& images, int columns) {
  if (images.empty() || columns < 1)
    fail("nothing to tile ({} images, {} columns)", images.size(), columns);
  const int w = images[0].width, h = images[0].height;
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  render::Image sheet{columns * w, rows * h,
                      std::vector<uint8_t>(3ull * columns * w * rows * h, 255)};
  for (size_t i = 0; i < images.size(); ++i) {
    if (images[i].width != w || images[i].height != h) fail("tile: images differ in size");
    const int x0 = static_cast<int>(i % columns) * w, y0 = static_cast<int>(i / columns) * h;
    for (int y = 0; y < h; ++y) {
      std::copy_n(images[i].pixel(0, y), 3 * w,
                  sheet.rgb.begin() + 3 * ((y0 + y) * sheet.width + x0));
    }
  }
  return sheet;
}

}  // namespace lagea::env

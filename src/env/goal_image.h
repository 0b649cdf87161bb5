// Goal images: the frame of the first success step of the scripted expert, per (task, variant,
// seed, camera, size), rendered exactly as training frames (Environment::render).
#pragma once

#include <string>
#include <vector>

#include "env/environment.h"
#include "render/image.h"

namespace lagea::env {

struct GoalImage {
  render::Image image;
  int step = 0;  // env step (1-based) of the first success; 0: posed (the expert did not succeed)
};

// Resets an environment built from `config` with its seed and runs the expert until the first
// success step (`camera` "" = the family's default). Where the expert does not succeed within the
// horizon, the task poses the goal as reached (Fetch: the object at the goal) from the episode's
// start; throws lagea::Error where it cannot.
GoalImage goal_image(const EnvConfig& config, const std::string& camera, int width, int height);

// Tiles equally sized images row-major into one picture, `columns` per row (for contact sheets).
render::Image tile(const std::vector<render::Image>& images, int columns);

}  // namespace lagea::env

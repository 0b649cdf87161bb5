// A throwaway task family, added the way a user's extension would be: this folder's files and one
// register_family() call. A puck on two damped slides pushed by two motors (no gripper, no mocap):
// 6-D observation, 2-D action, 150-step horizon, 4 substeps, camera "overhead". Tasks:
// slider-reach (expert succeeds) and slider-unstable (absurd motors: a full push diverges).
#pragma once

#include "tasks/registry.h"

namespace lagea::test {

// Registers the family on first use (registration is process-wide) and returns it.
const tasks::Family& slider_family();

}  // namespace lagea::test

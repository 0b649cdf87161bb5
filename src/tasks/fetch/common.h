// What the Fetch task files share: the family name, the success threshold, the action scale and
// the proportional moves the experts are made of.
#pragma once

#include "tasks/scene_math.h"

namespace lagea::tasks::fetch {

inline constexpr const char* kFamily = "fetch";
// Upstream: success when the achieved goal is closer than this to the desired one (all four).
inline constexpr double kSuccessDistance = 0.05;
// Upstream: an action unit moves the mocap this far per env step.
inline constexpr double kActionScale = 0.05;
// Upstream: 50-step episodes of 20 physics steps each.
inline constexpr int kHorizon = 50;
inline constexpr int kSubsteps = 20;

// Env steps since the episode began: the Fetch robot starts every episode's clock at 0.
int elapsed_steps(const Scene& scene);

// The action that moves point `from` toward `to`: a fraction `gain` of the gap per step, each
// axis clipped to [-1, 1], and the finger command (+1 opens; ignored where fingers are blocked).
Action move(const Vec3& from, const Vec3& to, float fingers, double gain = 0.6);

}  // namespace lagea::tasks::fetch

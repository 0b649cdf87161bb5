// Gymnasium-Robotics Fetch (v4) as a task family: upstream's spaces, 50-step horizon, 20
// substeps, the Fetch embodiment and the four tasks, with the names users know.
#include "tasks/family.h"

#include <algorithm>
#include <cctype>

#include "tasks/fetch/common.h"
#include "tasks/fetch/robot.h"

namespace lagea::tasks {

// Each task file defines its factory; listing it here registers it.
std::unique_ptr<Task> make_fetch_reach();
std::unique_ptr<Task> make_fetch_push();
std::unique_ptr<Task> make_fetch_slide();
std::unique_ptr<Task> make_fetch_pick_and_place();

namespace {

// "FetchPush-v4" -> "push"; "fetch-pick-and-place" -> "pickandplace": the part users vary.
std::string key(std::string_view name) {
  std::string k(name);
  if (const auto v = k.rfind("-v"); v != std::string::npos) k.resize(v);
  std::string out;
  for (char c : k) {
    if (c != '-' && c != '_') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out.starts_with("fetch") ? out.substr(5) : "";
}

// "FetchPush-v4", "FetchPush", "fetch-push", "fetch_push"; "fetch-pick-place" too (the paper's
// "PickPlace"). Version suffixes other than -v4 name upstream's older releases: refused.
std::optional<TaskName> resolve(const Family& family, std::string_view name) {
  if (const auto v = name.rfind("-v"); v != std::string_view::npos && name.substr(v) != "-v4") {
    return std::nullopt;
  }
  std::string k = key(name);
  if (k == "pickplace") k = "pickandplace";
  for (const auto& task : family.task_names()) {
    if (!k.empty() && key(task) == k) return TaskName{task, "", &family};
  }
  return std::nullopt;
}

}  // namespace

Family fetch_family() {
  return {
      .name = fetch::kFamily,
      .obs_dim = 28,
      .obs_layout =
          "upstream's observation then desired_goal: grip 0:3, object 3:6, object-grip 6:9, "
          "fingers 9:11, object euler 11:14, object velocity-grip 14:17, object spin 17:20, grip "
          "velocity 20:23, finger velocities 23:25, goal 25:28 (zero when hidden); Reach: grip "
          "0:3, fingers 3:5, grip velocity 5:8, finger velocities 8:10, goal 10:13",
      .action_dim = 4,
      .action_meaning =
          "mocap = gripper + 0.05 m x clip(a0:3); fingers ctrl = finger qpos + a3 (PickAndPlace "
          "only, +1 opens)",
      .horizon = fetch::kHorizon,
      .substeps = fetch::kSubsteps,
      .default_camera = "front",
      .cameras = {"front", "overview", "head_camera_rgb", "gripper_camera_rgb",
                  "external_camera_0"},
      // front: the table from the far side, close enough that the 5 cm block spans several
      // pixels at 84 px; overview: Gymnasium's own render view (distance 2.5, azimuth 132).
      .views = {{.name = "front",
                 .lookat = {1.35, 0.75, 0.42},
                 .distance = 1.0,
                 .azimuth = 180,
                 .elevation = -50},
                {.name = "overview",
                 .lookat = {1.3, 0.75, 0.55},
                 .distance = 2.5,
                 .azimuth = 132,
                 .elevation = -14}},
      .dense_reward_scale = 1.0,  // sparse rewards are -1/0 per step; a dense step stays in 0..1
      .upstream_dir = "fetch",
      .tasks = {make_fetch_reach, make_fetch_push, make_fetch_slide, make_fetch_pick_and_place},
      .make_embodiment = fetch::make_robot,
      .resolve = resolve,
  };
}

}  // namespace lagea::tasks

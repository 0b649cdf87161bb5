// A task family as data: what an environment over any of its tasks looks like (spaces, horizon,
// substeps, cameras), how user names resolve, and who builds its tasks and its robot. A family is
// a folder under src/tasks/ plus one line in registry.cc, or one register_family() call for
// extensions and tests (docs/tasks.md, "Adding a task family").
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/physics.h"
#include "tasks/embodiment.h"
#include "tasks/task.h"

namespace lagea::tasks {

struct Family;

// A user's task name resolved.
struct TaskName {
  std::string task;     // canonical name, e.g. "reach-v2"
  std::string variant;  // "fixed" or "random" when the name carried a suffix, else ""
  const Family* family = nullptr;
};

// A camera the family defines by pose (MuJoCo's free camera) rather than as a scene element, so
// that our scenes and the upstream ones both have it (Fetch: Gymnasium's render view).
struct View {
  std::string name;
  std::array<double, 3> lookat{};
  double distance = 1;
  double azimuth = 90;     // degrees
  double elevation = -30;  // degrees
};

using TaskFactory = std::unique_ptr<Task> (*)();
// Binds the family's robot to one environment's physics. `model` is that physics' private,
// mutable model copy (Meta-World fixes the weld in it). Throws lagea::Error naming a missing
// scene element.
using EmbodimentFactory = std::unique_ptr<Embodiment> (*)(sim::Physics& physics, mjModel* model);
// Maps a user's spelling onto one of the family's tasks; nullopt when it names none of them.
using NameResolver = std::optional<TaskName> (*)(const Family& family, std::string_view name);

struct Family {
  std::string name;                  // "metaworld"
  int obs_dim = 0;                   // observation size
  std::string obs_layout;            // what the slots hold, in a line
  int action_dim = 0;                // action size; actions are clipped to [-1, 1]
  std::string action_meaning;        // what the action slots do, in a line
  int horizon = 0;                   // env steps per episode (then truncated)
  int substeps = 1;                  // mj_step calls per env step (frame skip)
  std::string default_camera;        // training frames, goal images and videos by default
  std::vector<std::string> cameras;  // every scene of the family has these, or they are views
  std::vector<View> views;           // cameras given by pose; their names are in `cameras` too
  double dense_reward_scale = 1;     // dense reward = scale x the task's shaping in [0, 1]
  std::string upstream_dir;          // sub-folder of --assets holding the upstream scenes
  std::vector<TaskFactory> tasks;    // in listing order
  EmbodimentFactory make_embodiment = nullptr;
  NameResolver resolve = nullptr;  // null: canonical names only

  std::vector<std::string> task_names() const;
  const View* view(std::string_view camera) const;  // null for a scene camera
};

// The observation size of `task` in `family`: the task's own where it sets one. The goal fills
// the observation's last slots (zeros when hidden) in every family.
int obs_dim(const Family& family, const TaskInfo& task);

}  // namespace lagea::tasks

// What the four Fetch tasks share (upstream's FetchEnv with its per-task parameters): the goal
// marker `target0`, the object `object0` (body, free joint and site; none in Reach), sampling
// relative to the gripper's start as upstream, and the success test on the achieved goal.
//
// A Configuration holds what was drawn: `object` is the object's xy offset from the gripper's
// start, `extra` the goal's offset (for object tasks its z is the height above the resting
// object), and place() writes the absolute `goal`.
#pragma once

#include <optional>

#include "tasks/fetch/common.h"

namespace lagea::tasks::fetch {

struct Sampling {
  double object_range = 0;     // object xy offset uniform in +-range, at least 0.1 from the gripper
  double target_range = 0;     // goal offset uniform in +-range per axis
  Vec3 target_offset{};        // added to the goal offset
  bool target_in_air = false;  // object tasks: half of the goals lifted by U(0, 0.45)
};

class FetchTask : public Task {
 public:
  const TaskInfo& info() const override { return info_; }
  void bind(const sim::Physics& physics) override;
  Configuration sample(Rng& rng) const override;
  void place(Scene& scene, Configuration& config) const override;
  // The object0 site (the gripper in Reach, where the gripper is the achieved goal).
  Vec3 object_pos(const Scene& scene) const override;
  std::array<double, 4> object_quat(const Scene& scene) const override;  // (w, x, y, z)
  int grasp_body() const override { return info_.needs_grasp ? object_body_ : -1; }
  bool success(const Scene& scene, const Configuration& config) const override;
  // Upstream's dense reward is -distance; here 1 - tanh(distance / 0.1), and 1 at success.
  double dense_reward(const Scene& scene, const Configuration& config) const override;
  // The object at rest at the goal (Reach has none: its expert always gets there).
  bool pose_goal(Scene& scene, const Configuration& config) const override;

 protected:
  FetchTask(TaskInfo info, Sampling sampling) : info_(std::move(info)), sampling_(sampling) {}
  bool has_object() const { return !info_.goal_is_for_hand; }
  // The object's linear velocity in world coordinates (its free joint's first three dofs).
  Vec3 object_velocity(const Scene& scene) const;

 private:
  TaskInfo info_;
  Sampling sampling_;
  int target_ = -1, object_body_ = -1, object_joint_ = -1, object_site_ = -1;
};

// Upstream's initial joint positions: the robot base where the tables expect it (slide0 =
// `base_x`) and, where there is one, the object parked on the table (place() then moves it).
TaskInfo::Qpos initial_qpos(double base_x, std::optional<Vec3> object = {});

}  // namespace lagea::tasks::fetch

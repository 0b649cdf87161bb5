#include "slider_family.h"

#include <algorithm>
#include <cmath>

namespace lagea::test {
namespace {

using tasks::Vec3;

constexpr double kThreshold = 0.02;  // success: pointer within 2 cm of the goal (every slider task)
constexpr double kGoalRange = 0.2;   // goals uniform in [-0.2, 0.2]^2

// The pointer is the robot: its motors take the action, its state is the observation
// (position 0:2, velocity 2:4, goal 4:6, zero when hidden).
class Slider final : public tasks::Embodiment {
 public:
  explicit Slider(const sim::Physics& physics)
      : body_(physics.body_id("pointer")),
        joints_{physics.joint_id("slide_x"), physics.joint_id("slide_y")},
        motors_{physics.actuator_id("push_x"), physics.actuator_id("push_y")} {}

  void reset(sim::Physics& physics, const tasks::TaskInfo& task, int) override {
    for (int i = 0; i < 2; ++i) physics.joint_qpos(joints_[i]) = task.hand_init_pos[i];
    physics.forward();
  }
  void act(sim::Physics& physics, std::span<const float> action) override {
    for (int i = 0; i < 2; ++i) {
      physics.data()->ctrl[motors_[i]] = std::clamp(static_cast<double>(action[i]), -1.0, 1.0);
    }
  }
  void observe(const tasks::Task&, const tasks::Scene& scene, const tasks::Configuration& config,
               bool goal_observable, bool, std::span<float> obs) override {
    const sim::Physics& p = *scene.physics;
    const Vec3 at = hand(p);
    for (int i = 0; i < 2; ++i) {
      obs[i] = static_cast<float>(at[i]);
      obs[2 + i] = static_cast<float>(p.data()->qvel[p.model()->jnt_dofadr[joints_[i]]]);
      obs[4 + i] = goal_observable ? static_cast<float>(config.goal[i]) : 0.0f;
    }
  }

  Vec3 hand(const sim::Physics& physics) const override { return physics.body_pos(body_); }
  Vec3 tcp(const sim::Physics& physics) const override { return hand(physics); }
  double opening(const sim::Physics&) const override { return 1.0; }
  bool grasps(const sim::Physics&, int) const override { return false; }

 private:
  int body_;
  std::array<int, 2> joints_, motors_;
};

std::unique_ptr<tasks::Embodiment> make_slider(sim::Physics& physics, mjModel*) {
  return std::make_unique<Slider>(physics);
}

// Bring the pointer onto a goal on the floor; the "object" is the goal marker.
class SliderReach final : public tasks::Task {
 public:
  SliderReach(const char* name, const char* scene)
      : info_{.name = name,
              .family = "slider",
              .instruction = "Slide the red ball onto the green goal.",
              .scene = std::string(LAGEA_TEST_SCENE_DIR) + "/" + scene,
              .hand_init_pos = {-0.1, -0.15, 0},
              .goal_is_for_hand = true} {}

  const tasks::TaskInfo& info() const override { return info_; }
  void bind(const sim::Physics& physics) override { goal_ = physics.site_id("goal"); }
  tasks::Configuration sample(Rng& rng) const override {
    tasks::Configuration c;
    c.goal = {rng.uniform(-kGoalRange, kGoalRange), rng.uniform(-kGoalRange, kGoalRange), 0.03};
    return c;
  }
  void place(tasks::Scene& scene, tasks::Configuration& config) const override {
    std::copy(config.goal.begin(), config.goal.end(), scene.model->site_pos + 3 * goal_);
    scene.physics->forward();
  }
  Vec3 object_pos(const tasks::Scene& scene) const override {
    return scene.physics->site_pos(goal_);
  }
  std::array<double, 4> object_quat(const tasks::Scene&) const override { return {1, 0, 0, 0}; }
  bool success(const tasks::Scene& scene, const tasks::Configuration& config) const override {
    const Vec3 at = scene.embodiment->tcp(*scene.physics);
    return std::hypot(at[0] - config.goal[0], at[1] - config.goal[1]) <= kThreshold;
  }
  // Proportional push; the slides' damping keeps it from overshooting much.
  tasks::Action expert(const tasks::Scene& scene,
                       const tasks::Configuration& config) const override {
    const Vec3 at = scene.embodiment->tcp(*scene.physics);
    tasks::Action a(2);
    for (int i = 0; i < 2; ++i) {
      a[i] = static_cast<float>(std::clamp(20.0 * (config.goal[i] - at[i]), -1.0, 1.0));
    }
    return a;
  }

 private:
  tasks::TaskInfo info_;
  int goal_ = -1;
};

std::unique_ptr<tasks::Task> make_slider_reach() {
  return std::make_unique<SliderReach>("slider-reach", "slider.xml");
}
std::unique_ptr<tasks::Task> make_slider_unstable() {
  return std::make_unique<SliderReach>("slider-unstable", "slider_unstable.xml");
}

tasks::Family spec() {
  return {.name = "slider",
          .obs_dim = 6,
          .obs_layout = "pointer xy 0:2, velocity 2:4, goal xy 4:6 (zero when hidden)",
          .action_dim = 2,
          .action_meaning = "motor force along x and y (x 4 N)",
          .horizon = 150,
          .substeps = 4,
          .default_camera = "overhead",
          .cameras = {"overhead", "side"},
          .tasks = {make_slider_reach, make_slider_unstable},
          .make_embodiment = make_slider};
}

}  // namespace

const tasks::Family& slider_family() {
  static const tasks::Family& family = tasks::register_family(spec());
  return family;
}

}  // namespace lagea::test

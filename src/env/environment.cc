#include "env/environment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/rng_streams.h"
#include "render/renderer.h"
#include "tasks/registry.h"

namespace lagea::env {
namespace {

namespace fs = std::filesystem;

std::string scene_path(const EnvConfig& config, const tasks::Family& family,
                       const tasks::TaskInfo& info) {
  if (config.assets.empty()) return (fs::path(LAGEA_SCENE_DIR) / info.scene).string();
  if (!fs::is_directory(config.assets)) {
    fail("--assets directory '{}' does not exist (expected the {} asset folder with {}/ inside)",
         config.assets, family.name, family.upstream_dir);
  }
  if (info.upstream_scene.empty()) fail("task '{}' has no upstream scene (--assets)", info.name);
  return (fs::path(config.assets) / family.upstream_dir / info.upstream_scene).string();
}

std::string variant_of(const EnvConfig& config, const std::string& from_name) {
  const std::string& v = from_name.empty() ? config.variant : from_name;
  if (v != "fixed" && v != "random") fail("variant '{}' is invalid (expected fixed or random)", v);
  return v;
}

std::shared_ptr<mjModel> private_copy(const sim::SharedModel& loaded) {
  mjModel* copy = mj_copyModel(nullptr, loaded.get());
  if (!copy) fail("cannot copy the scene model");
  return std::shared_ptr<mjModel>(copy, sim::ModelDeleter{});
}

}  // namespace

Environment::Environment(const EnvConfig& config) : config_(config) {
  const auto name = tasks::resolve_task_name(config.task);
  family_ = name.family;
  fixed_ = variant_of(config, name.variant) == "fixed";
  if (config.reward != "sparse" && config.reward != "dense") {
    fail("reward '{}' is invalid (expected sparse or dense)", config.reward);
  }
  task_ = tasks::make_task(name.task);
  model_ = private_copy(sim::load_model_file(scene_path(config, *family_, task_->info())));
  physics_ = std::make_unique<sim::Physics>(model_);
  embodiment_ = family_->make_embodiment(*physics_, model_.get());
  task_->bind(*physics_);
  rng_ = stream_rng(config.seed, RngStream::kEnvironment);
  // The fixed variant's configuration is the random variant's first one for the same seed.
  if (fixed_) configuration_ = task_->sample(rng_);
}

Environment::~Environment() = default;
Environment::Environment(Environment&&) noexcept = default;
Environment& Environment::operator=(Environment&&) noexcept = default;

tasks::Scene Environment::scene() const {
  return {model_.get(), physics_.get(), embodiment_.get()};
}

Step Environment::reset(std::optional<uint64_t> seed) {
  if (seed) rng_ = Rng::derive(*seed, static_cast<uint64_t>(RngStream::kEnvironment));
  physics_->reset();
  embodiment_->reset(*physics_, task_->info(), family_->substeps);
  // no action has been taken yet: a scene that diverges here is broken, not a policy's doing
  if (physics_->diverged()) {
    fail("the simulation diverged while resetting the robot on {}: the scene is unstable",
         task_->info().name);
  }
  if (!fixed_) configuration_ = task_->sample(rng_);
  tasks::Scene s = scene();
  task_->place(s, configuration_);
  elapsed_ = 0;
  return {.obs = observe(/*first=*/true), .info = make_info()};
}

Step Environment::step(std::span<const float> action) {
  if (std::ssize(action) != action_dim()) {
    fail("action has {} values (expected {})", action.size(), action_dim());
  }
  for (float a : action) {
    if (!std::isfinite(a)) fail("action contains a non-finite value ({})", a);
  }
  if (physics_->diverged()) fail("step() after the simulation diverged: call reset()");
  if (elapsed_ >= horizon()) fail("step() after the {}-step horizon: call reset()", horizon());
  embodiment_->act(*physics_, action);
  const bool diverged = physics_->step(family_->substeps);
  if (!diverged) embodiment_->after_step(*physics_);
  ++elapsed_;

  Step out{.obs = observe(/*first=*/false), .info = make_info()};
  if (diverged) out.info.success = false;
  if (!diverged) out.progress = task_->dense_reward(scene(), configuration_);
  const bool dense = config_.reward == "dense";
  if (dense && !diverged) {
    out.reward = family_->dense_reward_scale * out.progress;
  } else if (!dense) {
    out.reward = out.info.success ? 0.0 : -1.0;  // success - 1
  }
  out.diverged = diverged;
  out.truncated = diverged || elapsed_ >= horizon();
  return out;
}

std::vector<float> Environment::observe(bool first) {
  std::vector<float> obs(obs_dim(), 0.0f);
  embodiment_->observe(*task_, scene(), configuration_, !fixed_, first, obs);
  return obs;
}

StepInfo Environment::make_info() const {
  const tasks::Scene s = scene();
  const tasks::Embodiment& robot = *embodiment_;
  StepInfo info;
  info.success = task_->success(s, configuration_);
  info.hand = robot.hand(*physics_);
  info.tcp = robot.tcp(*physics_);
  info.object = task_->object_pos(s);
  info.goal = configuration_.goal;
  info.finger_opening = robot.opening(*physics_);
  info.num_contacts = physics_->data()->ncon;
  info.object_grasped = robot.grasps(*physics_, task_->grasp_body());
  info.elapsed_steps = elapsed_;
  return info;
}

render::Image Environment::render(const std::string& camera, int width, int height) {
  if (!renderer_) renderer_ = std::make_unique<render::Renderer>(physics_->shared_model());
  const std::string& name = camera.empty() ? default_camera() : camera;
  render::Image image;
  if (const tasks::View* v = family_->view(name)) {
    const render::FreeCamera free{v->lookat, v->distance, v->azimuth, v->elevation};
    renderer_->render(physics_->data(), free, width, height, image);
  } else {
    renderer_->render(physics_->data(), name, width, height, image);
  }
  return image;
}

bool Environment::pose_goal() {
  tasks::Scene s = scene();
  if (!task_->pose_goal(s, configuration_)) return false;
  elapsed_ = horizon();
  return true;
}

std::vector<float> Environment::expert_action() const {
  return task_->expert(scene(), configuration_);
}

}  // namespace lagea::env

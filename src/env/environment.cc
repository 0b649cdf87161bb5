#include "env/environment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "render/renderer.h"
#include "tasks/metaworld/common.h"
#include "tasks/registry.h"

namespace lagea::env {
namespace {

namespace fs = std::filesystem;

// Upstream hand reset: 50 x (mocap to the start, one env step) with the gripper open.
constexpr int kHandResetIterations = 50;
// Mocap orientation (w, x, y, z) = normalised (1, 0, 1, 0): fingers pointing down.
constexpr double kHalfSqrt2 = 0.70710678118654752;
constexpr double kMocapQuat[4] = {kHalfSqrt2, 0, kHalfSqrt2, 0};

std::string scene_path(const EnvConfig& config, const tasks::TaskInfo& info) {
  if (config.assets.empty()) return (fs::path(LAGEA_SCENE_DIR) / info.scene).string();
  if (!fs::is_directory(config.assets)) {
    fail(
        "--assets directory '{}' does not exist (expected the Meta-World asset folder with "
        "sawyer_xyz/ inside)",
        config.assets);
  }
  return (fs::path(config.assets) / "sawyer_xyz" / info.upstream_scene).string();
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

// On MuJoCo 2.2.2 the weld's relative pose defaults to the scene's initial offset between hand
// and mocap; Meta-World wants the hand exactly at the mocap (identity relative pose).
void fix_weld(mjModel* model, int weld) {
  static constexpr double kIdentity[mjNEQDATA] = {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1};
  std::copy(std::begin(kIdentity), std::end(kIdentity), model->eq_data + mjNEQDATA * weld);
}

}  // namespace

Environment::Environment(const EnvConfig& config) : config_(config) {
  const auto name = tasks::resolve_task_name(config.task);
  fixed_ = variant_of(config, name.variant) == "fixed";
  if (config.reward != "sparse" && config.reward != "dense") {
    fail("reward '{}' is invalid (expected sparse or dense)", config.reward);
  }
  task_ = tasks::make_task(name.task);
  model_ = private_copy(sim::load_model_file(scene_path(config, task_->info())));
  physics_ = std::make_unique<sim::Physics>(model_);
  gripper_ = std::make_unique<tasks::Gripper>(*physics_);
  fix_weld(model_.get(), gripper_->weld());
  task_->bind(*physics_);
  rng_ = Rng::derive(static_cast<uint64_t>(config.seed), 0);
  // The fixed variant's configuration is the random variant's first one for the same seed.
  if (fixed_) configuration_ = task_->sample(rng_);
}

Environment::~Environment() = default;
Environment::Environment(Environment&&) noexcept = default;
Environment& Environment::operator=(Environment&&) noexcept = default;

tasks::Scene Environment::scene() const { return {model_.get(), physics_.get(), gripper_.get()}; }

void Environment::reset_hand() {
  mjData* d = physics_->data();
  const auto& start = task_->info().hand_init_pos;
  for (int i = 0; i < kHandResetIterations; ++i) {
    std::copy(start.begin(), start.end(), d->mocap_pos + 3 * gripper_->mocap());
    std::copy(std::begin(kMocapQuat), std::end(kMocapQuat), d->mocap_quat + 4 * gripper_->mocap());
    d->ctrl[gripper_->right_actuator()] = -1;
    d->ctrl[gripper_->left_actuator()] = 1;
    physics_->step(kFrameSkip);
  }
}

Step Environment::reset(std::optional<uint64_t> seed) {
  if (seed) rng_ = Rng::derive(*seed, 0);
  physics_->reset();
  reset_hand();
  if (!fixed_) configuration_ = task_->sample(rng_);
  tasks::Scene s = scene();
  task_->place(s, configuration_);
  elapsed_ = 0;
  std::vector<float> obs = observe();
  std::copy(obs.begin(), obs.begin() + 18, previous_.begin());
  // At reset the previous-frame block equals the current frame.
  std::copy(previous_.begin(), previous_.end(), obs.begin() + 18);
  return {std::move(obs), 0.0, false, false, make_info()};
}

Step Environment::step(std::span<const float> action) {
  if (action.size() != kActionDim) {
    fail("action has {} values (expected {})", action.size(), kActionDim);
  }
  for (float a : action) {
    if (!std::isfinite(a)) fail("action contains a non-finite value ({})", a);
  }
  if (elapsed_ >= kHorizon) fail("step() after the {}-step horizon: call reset()", kHorizon);
  mjData* d = physics_->data();
  double* mocap = d->mocap_pos + 3 * gripper_->mocap();
  for (int i = 0; i < 3; ++i) {
    const double delta = std::clamp(static_cast<double>(action[i]), -1.0, 1.0) / 100.0;
    mocap[i] = std::clamp(mocap[i] + delta, tasks::mw::kHandLow[i], tasks::mw::kHandHigh[i]);
  }
  std::copy(std::begin(kMocapQuat), std::end(kMocapQuat), d->mocap_quat + 4 * gripper_->mocap());
  const double grip = std::clamp(static_cast<double>(action[3]), -1.0, 1.0);
  d->ctrl[gripper_->right_actuator()] = grip;
  d->ctrl[gripper_->left_actuator()] = -grip;
  physics_->step(kFrameSkip);
  ++elapsed_;

  std::vector<float> obs = observe();
  std::copy(previous_.begin(), previous_.end(), obs.begin() + 18);
  std::copy(obs.begin(), obs.begin() + 18, previous_.begin());
  StepInfo info = make_info();
  const double reward = config_.reward == "dense"
                            ? kDenseRewardScale * task_->dense_reward(scene(), configuration_)
                            : (info.success ? 0.0 : -1.0);  // success - 1
  return {std::move(obs), reward, false, elapsed_ >= kHorizon, info};
}

// Slots 0:18 are this frame; 18:36 (previous frame) are filled by the caller; 36:39 the goal.
std::vector<float> Environment::observe() {
  const tasks::Scene s = scene();
  std::vector<float> obs(kObsDim, 0.0f);
  const auto hand = gripper_->hand(*physics_);
  for (int i = 0; i < 3; ++i) obs[i] = static_cast<float>(hand[i]);
  obs[3] = static_cast<float>(gripper_->opening(*physics_));
  const auto object = task_->object_pos(s);
  for (int i = 0; i < 3; ++i) obs[4 + i] = static_cast<float>(object[i]);
  if (task_->info().quat_order != tasks::QuatOrder::kZero) {
    const auto quat = task_->object_quat(s);
    for (int i = 0; i < 4; ++i) obs[7 + i] = static_cast<float>(quat[i]);
  }
  if (!fixed_) {
    for (int i = 0; i < 3; ++i) obs[36 + i] = static_cast<float>(configuration_.goal[i]);
  }
  return obs;
}

StepInfo Environment::make_info() const {
  const tasks::Scene s = scene();
  StepInfo info;
  info.success = task_->success(s, configuration_);
  info.hand = gripper_->hand(*physics_);
  info.tcp = gripper_->tcp(*physics_);
  info.object = task_->object_pos(s);
  info.goal = configuration_.goal;
  info.finger_opening = gripper_->opening(*physics_);
  info.num_contacts = physics_->data()->ncon;
  info.object_grasped = gripper_->grasps(*physics_, task_->grasp_body());
  info.elapsed_steps = elapsed_;
  return info;
}

render::Image Environment::render(const std::string& camera, int width, int height) {
  if (!renderer_) renderer_ = std::make_unique<render::Renderer>(physics_->shared_model());
  return renderer_->render(physics_->data(), camera, width, height);
}

std::vector<float> Environment::expert_action() const {
  const auto a = task_->expert(scene(), configuration_);
  return {a.begin(), a.end()};
}

}  // namespace lagea::env

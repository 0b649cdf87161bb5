#include "experiments/train_env.h"

#include "core/error.h"
#include "env/goal_image.h"

namespace lagea::experiments {
namespace {

EnvStep convert(env::Step&& s) {
  return {.obs = std::move(s.obs),
          .reward = static_cast<float>(s.reward),
          .terminated = s.terminated,
          .truncated = s.truncated,
          .diverged = s.diverged,
          .success = s.info.success,
          .progress = s.progress,
          .info = s.info};
}

class TaskEnv final : public TrainEnv {
 public:
  explicit TaskEnv(const env::EnvConfig& config) : env_(config) {}
  int obs_dim() const override { return env_.obs_dim(); }
  int action_dim() const override { return env_.action_dim(); }
  EnvStep reset(uint64_t seed) override { return convert(env_.reset(seed)); }
  EnvStep step(std::span<const float> action) override { return convert(env_.step(action)); }
  bool fixed_goal() const override { return !env_.goal_observable(); }

  std::string instruction() const override { return env_.task().instruction; }
  std::string default_camera() const override { return env_.default_camera(); }
  render::Image render(const std::string& camera, int width, int height) override {
    return env_.render(camera, width, height);
  }
  render::Image goal_image(const std::string& camera, int width, int height) const override {
    return env::goal_image(env_.config(), camera, width, height).image;
  }
  feedback::EpisodeRecorder episode_recorder(int num_frames) const override {
    return feedback::EpisodeRecorder(env_, num_frames);
  }
  std::vector<float> expert_action() const override { return env_.expert_action(); }

 private:
  env::Environment env_;
};

[[noreturn]] void missing(const char* what) {
  fail("this environment has no {}: the shaping methods need a task environment (env.task)", what);
}

}  // namespace

std::string TrainEnv::instruction() const { missing("task instruction"); }
std::string TrainEnv::default_camera() const { missing("camera"); }
render::Image TrainEnv::render(const std::string&, int, int) { missing("camera"); }
render::Image TrainEnv::goal_image(const std::string&, int, int) const { missing("goal image"); }
feedback::EpisodeRecorder TrainEnv::episode_recorder(int) const { missing("task to reflect on"); }
std::vector<float> TrainEnv::expert_action() const { missing("scripted expert"); }

std::unique_ptr<TrainEnv> make_task_env(const env::EnvConfig& config) {
  return std::make_unique<TaskEnv>(config);
}

}  // namespace lagea::experiments

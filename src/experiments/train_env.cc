#include "experiments/train_env.h"

namespace lagea::experiments {
namespace {

EnvStep convert(env::Step&& s) {
  return {std::move(s.obs), static_cast<float>(s.reward), s.terminated, s.truncated,
          s.info.success, s.info};
}

class MetaWorldEnv final : public TrainEnv {
 public:
  explicit MetaWorldEnv(const env::EnvConfig& config) : env_(config) {}
  int obs_dim() const override { return env_.obs_dim(); }
  int action_dim() const override { return env_.action_dim(); }
  EnvStep reset(uint64_t seed) override { return convert(env_.reset(seed)); }
  EnvStep step(std::span<const float> action) override { return convert(env_.step(action)); }
  bool fixed_goal() const override { return !env_.goal_observable(); }
  env::Environment* environment() override { return &env_; }

 private:
  env::Environment env_;
};

}  // namespace

std::unique_ptr<TrainEnv> make_metaworld_env(const env::EnvConfig& config) {
  return std::make_unique<MetaWorldEnv>(config);
}

}  // namespace lagea::experiments

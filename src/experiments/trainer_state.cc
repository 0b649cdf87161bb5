#include "experiments/trainer_state.h"

#include <algorithm>

#include "core/error.h"

namespace lagea::experiments {
namespace {

constexpr const char* kPrefix = "trainer.";

}  // namespace

void TrainerState::begin_episode(uint64_t seed) {
  episode_seed = seed;
  episode_step = 0;
  episode_return = 0;
  success_any = success_final = diverged = false;
  episode_updates = 0;
  episode_losses.fill(0.0);
  std::fill(episode_stats.begin(), episode_stats.end(), 0.0);
}

void TrainerState::add_step(int64_t row, double reward, bool success, bool diverged_now) {
  if (episode_step == 0) episode_first_row = row;
  episode_return += reward;
  success_any = success_any || success;
  success_final = success;
  diverged = diverged_now;
  diverged_episodes += diverged_now ? 1 : 0;
  ++episode_step;
  ++step;
}

void TrainerState::add_update(const learn::SacStats& s, std::span<const double> stats) {
  auto& sum = episode_losses;
  sum[0] += s.critic_loss, sum[1] += s.actor_loss, sum[2] += s.alpha_loss;
  sum[3] += s.alpha, sum[4] += s.q_mean, sum[5] += s.entropy;
  for (size_t i = 0; i < stats.size(); ++i) episode_stats[i] += stats[i];
  ++episode_updates;
}

void TrainerState::add_eval(const EvalResult& r) {
  last_eval = r;
  last_eval_step = step;
  best_success = std::max(best_success, r.success_final);
  if (r.success_final >= 1.0 && first_solved_step < 0) first_solved_step = step;
}

TrainResult TrainerState::result(const std::filesystem::path& run_dir, int64_t resumed_from,
                                 bool interrupted, double wall) const {
  return {run_dir, step,      resumed_from, episode,           interrupted,
          wall,    last_eval, best_success, first_solved_step, diverged_episodes};
}

void save_trainer_state(learn::ArchiveWriter& out, TrainerState& state, const Rng& rng,
                        const std::vector<float>& obs, const std::vector<float>& episode_actions) {
  state.visit([&out](const char* name, const auto& field) {
    out.put_value(std::string(kPrefix) + name, field);
  });
  out.put_vector("trainer.episode_stats", state.episode_stats);
  out.put("trainer.rng", rng.save());
  out.put_vector("trainer.obs", obs);
  out.put_vector("trainer.episode_actions", episode_actions);
}

int64_t checkpoint_step(const learn::ArchiveReader& in) {
  return in.get_value<int64_t>(std::string(kPrefix) + "step");
}

void restore_trainer_state(const learn::ArchiveReader& in, TrainerState& state, Rng& rng,
                           std::vector<float>& obs, std::vector<float>& episode_actions,
                           const learn::ReplayLayout& layout, size_t num_stats) {
  state.visit([&in](const char* name, auto& field) {
    field = in.get_value<std::decay_t<decltype(field)>>(std::string(kPrefix) + name);
  });
  state.episode_stats = in.get_vector<double>("trainer.episode_stats");
  rng.restore(in.get("trainer.rng"));
  obs = in.get_vector<float>("trainer.obs");
  episode_actions = in.get_vector<float>("trainer.episode_actions");
  if (state.episode_stats.size() != num_stats || obs.size() != size_t(layout.obs_dim) ||
      episode_actions.size() != size_t(state.episode_step) * layout.action_dim) {
    fail(
        "checkpoint was written by a different method or environment ({} method stats, {}-D "
        "observation, {} actions for {} steps)",
        state.episode_stats.size(), obs.size(), episode_actions.size(), state.episode_step);
  }
}

}  // namespace lagea::experiments

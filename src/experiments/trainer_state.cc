#include "experiments/trainer_state.h"

#include "core/error.h"

namespace lagea::experiments {
namespace {

constexpr const char* kPrefix = "trainer.";

template <typename T>
std::span<const char> bytes_of(const std::vector<T>& v) {
  return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)};
}

template <typename T>
void read_vector(const learn::ArchiveReader& in, const std::string& name, std::vector<T>& v) {
  uint64_t size = in.size(name);
  if (size % sizeof(T) != 0) fail("checkpoint record '{}' has a partial element", name);
  v.resize(size / sizeof(T));
  in.read_into(name, {reinterpret_cast<char*>(v.data()), size});
}

}  // namespace

void save_trainer_state(learn::ArchiveWriter& out, TrainerState& state, const Rng& rng,
                        const std::vector<float>& obs, const std::vector<float>& episode_actions) {
  state.visit([&out](const char* name, const auto& field) {
    out.put_value(std::string(kPrefix) + name, field);
  });
  out.put("trainer.episode_stats", bytes_of(state.episode_stats));
  out.put("trainer.rng", rng.save());
  out.put("trainer.obs", bytes_of(obs));
  out.put("trainer.episode_actions", bytes_of(episode_actions));
}

void restore_trainer_state(const learn::ArchiveReader& in, TrainerState& state, Rng& rng,
                           std::vector<float>& obs, std::vector<float>& episode_actions,
                           const learn::ReplayLayout& layout, size_t num_stats) {
  state.visit([&in](const char* name, auto& field) {
    field = in.get_value<std::decay_t<decltype(field)>>(std::string(kPrefix) + name);
  });
  read_vector(in, "trainer.episode_stats", state.episode_stats);
  rng.restore(in.get("trainer.rng"));
  read_vector(in, "trainer.obs", obs);
  read_vector(in, "trainer.episode_actions", episode_actions);
  if (state.episode_stats.size() != num_stats || obs.size() != size_t(layout.obs_dim) ||
      episode_actions.size() != size_t(state.episode_step) * layout.action_dim) {
    fail(
        "checkpoint was written by a different method or environment ({} shaping stats, {}-D "
        "observation, {} actions for {} steps)",
        state.episode_stats.size(), obs.size(), episode_actions.size(), state.episode_step);
  }
}

}  // namespace lagea::experiments

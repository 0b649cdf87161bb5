// The training loop's counters and the parts of its state a checkpoint needs besides the agent,
// the replay buffer and the pipeline's stages: each field is listed once in visit(), which both
// saves and restores it as a named checkpoint record.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "core/rng.h"
#include "experiments/evaluate.h"
#include "experiments/train_result.h"
#include "learn/archive.h"
#include "learn/replay_buffer.h"
#include "learn/sac.h"

namespace lagea::experiments {

struct TrainerState {
  int64_t step = 0;               // env steps taken in the run
  int64_t episode = 0;            // id of the episode in progress
  int episode_step = 0;           // steps taken in it
  int64_t episode_first_row = 0;  // its step 0's buffer row
  uint64_t episode_seed = 0;      // its reset seed (resume replays it)
  double episode_return = 0;
  bool success_any = false;
  bool success_final = false;     // the success test after its latest step
  bool diverged = false;          // it ended because the simulation diverged
  int64_t diverged_episodes = 0;  // over the run
  int64_t episode_updates = 0;
  std::array<double, 6> episode_losses{};  // sums over the episode's updates, metrics.csv order
  std::vector<double> episode_stats;       // (method stats) sums over its updates
  EvalResult last_eval;
  int64_t last_eval_step = -1;
  double best_success = 0;
  int64_t first_solved_step = -1;
  // metrics.csv / eval.csv rows at the checkpoint, where resume cuts back to (rows, not bytes:
  // their clock columns' widths would make the checkpoint differ from run to run)
  int64_t metrics_rows = 0;
  int64_t eval_rows = 0;

  // A new episode from reset seed `seed`: its counters and sums start over.
  void begin_episode(uint64_t seed);
  // One env step stored at replay row `row`: the episode's and the run's counters.
  void add_step(int64_t row, double reward, bool success, bool diverged);
  // One update's SAC statistics and method statistics, summed over the episode.
  void add_update(const learn::SacStats& sac, std::span<const double> stats);
  // An evaluation at the current step.
  void add_eval(const EvalResult& result);
  // What train() reports for this state.
  TrainResult result(const std::filesystem::path& run_dir, int64_t resumed_from, bool interrupted,
                     double wall_s) const;

  template <class V>
  void visit(V&& v) {
    v("step", step), v("episode", episode), v("episode_step", episode_step);
    v("episode_first_row", episode_first_row), v("episode_seed", episode_seed);
    v("episode_return", episode_return), v("success_any", success_any);
    v("success_final", success_final), v("diverged", diverged);
    v("diverged_episodes", diverged_episodes);
    v("episode_updates", episode_updates), v("episode_losses", episode_losses);
    // field by field: the struct's padding would be whatever the stack held
    v("last_eval.episodes", last_eval.episodes);
    v("last_eval.success_final", last_eval.success_final);
    v("last_eval.success_any", last_eval.success_any);
    v("last_eval.mean_return", last_eval.mean_return), v("last_eval_step", last_eval_step);
    v("best_success", best_success), v("first_solved_step", first_solved_step);
    v("metrics_rows", metrics_rows), v("eval_rows", eval_rows);
  }
};

void save_trainer_state(learn::ArchiveWriter& out, TrainerState& state, const Rng& rng,
                        const std::vector<float>& obs, const std::vector<float>& episode_actions);
// The env steps the run had taken when the checkpoint `in` was written (TrainerState::step).
int64_t checkpoint_step(const learn::ArchiveReader& in);
// Throws lagea::Error if the records do not fit `layout` and `num_stats`.
void restore_trainer_state(const learn::ArchiveReader& in, TrainerState& state, Rng& rng,
                           std::vector<float>& obs, std::vector<float>& episode_actions,
                           const learn::ReplayLayout& layout, size_t num_stats);

}  // namespace lagea::experiments

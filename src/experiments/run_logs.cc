#include "experiments/run_logs.h"

#include <algorithm>
#include <cmath>

#include "experiments/stage_clock.h"

namespace lagea::experiments {
namespace {

const std::vector<std::string> kEpisodeColumns = {"step",        "episode", "return",  "success",
                                                  "success_any", "length",  "diverged"};
// The means of learn::SacStats, in TrainerState::episode_losses order.
const std::vector<std::string> kSacColumns = {"critic_loss", "actor_loss", "alpha_loss",
                                              "alpha",       "q",          "entropy"};
const std::vector<std::string> kEvalColumns = {"step",        "episodes", "success",
                                               "success_any", "return",   "wall_s"};

std::vector<std::string> metrics_header(const std::vector<std::string>& stat_columns) {
  std::vector<std::string> h = kEpisodeColumns;
  h.insert(h.end(), kSacColumns.begin(), kSacColumns.end());
  h.push_back("sps");
  h.insert(h.end(), stat_columns.begin(), stat_columns.end());
  h.insert(h.end(), StageClock::columns().begin(), StageClock::columns().end());
  return h;
}

}  // namespace

RunLogs::RunLogs(const RunDir& dir, const std::vector<std::string>& stat_columns,
                 const TrainerState* state)
    : metrics_(std::make_unique<CsvLog>(dir.metrics(), metrics_header(stat_columns),
                                        state ? state->metrics_bytes : -1)),
      eval_(std::make_unique<CsvLog>(dir.eval(), kEvalColumns, state ? state->eval_bytes : -1)) {}

void RunLogs::episode(const TrainerState& s, double seconds, const std::vector<double>& times) {
  double n = std::max<int64_t>(s.episode_updates, 1);
  std::vector<double> row = {double(s.step),          double(s.episode),     s.episode_return,
                             double(s.success_final), double(s.success_any), double(s.episode_step),
                             double(s.diverged)};
  for (double sum : s.episode_losses) row.push_back(s.episode_updates ? sum / n : NAN);
  row.push_back(s.episode_step / std::max(seconds, 1e-9));
  for (double sum : s.episode_stats) row.push_back(s.episode_updates ? sum / n : NAN);
  row.insert(row.end(), times.begin(), times.end());
  metrics_->row(row);
}

void RunLogs::eval(int64_t step, const EvalResult& r, double wall_s) {
  eval_->row(
      {double(step), double(r.episodes), r.success_final, r.success_any, r.mean_return, wall_s});
}

void RunLogs::sizes(TrainerState& state) const {
  state.metrics_bytes = metrics_->bytes();
  state.eval_bytes = eval_->bytes();
}

}  // namespace lagea::experiments

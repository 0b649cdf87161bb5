#include "experiments/run_logs.h"

#include <algorithm>
#include <cmath>

#include "experiments/scalar_tags.h"
#include "experiments/stage_clock.h"

namespace lagea::experiments {
namespace {

const std::vector<std::string> kEpisodeColumns = {"step",        "episode", "return",  "success",
                                                  "success_any", "length",  "diverged"};
// The means of learn::SacStats, in TrainerState::episode_losses order.
const std::vector<std::string> kSacColumns = {"critic_loss", "actor_loss", "alpha_loss",
                                              "alpha",       "q",          "entropy"};
// task_progress: the task's dense progress (env::Step), the episodes' mean over their steps and at
// their last step; it shows a policy getting nearer before any success.
const std::vector<std::string> kEvalColumns = {
    "step",   "episodes", "success",       "success_any",
    "return", "wall_s",   "task_progress", "task_progress_final"};

std::vector<std::string> metrics_header(const std::vector<std::string>& stat_columns,
                                        const std::vector<std::string>& count_columns) {
  std::vector<std::string> h = kEpisodeColumns;
  h.insert(h.end(), kSacColumns.begin(), kSacColumns.end());
  h.push_back("sps");
  h.insert(h.end(), stat_columns.begin(), stat_columns.end());
  h.insert(h.end(), count_columns.begin(), count_columns.end());
  h.insert(h.end(), StageClock::columns().begin(), StageClock::columns().end());
  return h;
}

constexpr std::string_view kConfigTag = "config";

std::vector<std::string> tags(CsvLogKind log, const std::vector<std::string>& header) {
  std::vector<std::string> out;
  for (const auto& column : header) out.push_back(scalar_tag(log, column));
  return out;
}

// The event files a new session continues: a new run's are gone (its CSVs start over too); a
// resumed run's keep only the steps its checkpoint had logged (the closing evaluation of the
// session before came after the checkpoint, so it goes, as it goes from eval.csv).
void prepare_event_files(const RunDir& dir, const TrainerState* state) {
  if (!state) {
    for (const auto& file : event_files(dir.root)) std::filesystem::remove(file);
    return;
  }
  trim_event_files(dir.root, [state](std::string_view tag, int64_t step) {
    if (tag == kConfigTag) return step < state->step;  // this session writes its own
    return step <= (tag.starts_with(kEvalNamespace) ? state->last_eval_step : state->step);
  });
}

// A TOML document as a Markdown code block (indented), for TensorBoard's text dashboard.
std::string markdown_code(const std::string& text) {
  std::string out = "    ";
  for (char c : text) out += c == '\n' ? std::string("\n    ") : std::string(1, c);
  return out;
}

}  // namespace

RunLogs::RunLogs(const RunDir& dir, const std::vector<std::string>& stat_columns,
                 const std::vector<std::string>& count_columns, const std::string& config_toml,
                 const TrainerState* state)
    : metrics_(std::make_unique<CsvLog>(dir.metrics(), metrics_header(stat_columns, count_columns),
                                        state ? state->metrics_rows : -1)),
      eval_(std::make_unique<CsvLog>(dir.eval(), kEvalColumns, state ? state->eval_rows : -1)),
      metrics_tags_(tags(CsvLogKind::metrics, metrics_header(stat_columns, count_columns))),
      eval_tags_(tags(CsvLogKind::eval, kEvalColumns)) {
  prepare_event_files(dir, state);
  events_ = std::make_unique<EventFile>(dir.root);
  events_->text(state ? state->step : 0, std::string(kConfigTag), markdown_code(config_toml));
}

void RunLogs::episode(const TrainerState& s, double seconds, std::span<const double> counts,
                      const std::vector<double>& times) {
  double n = std::max<int64_t>(s.episode_updates, 1);
  std::vector<double> row = {double(s.step),          double(s.episode),     s.episode_return,
                             double(s.success_final), double(s.success_any), double(s.episode_step),
                             double(s.diverged)};
  for (double sum : s.episode_losses) row.push_back(s.episode_updates ? sum / n : NAN);
  row.push_back(s.episode_step / std::max(seconds, 1e-9));
  for (double sum : s.episode_stats) row.push_back(s.episode_updates ? sum / n : NAN);
  row.insert(row.end(), counts.begin(), counts.end());
  row.insert(row.end(), times.begin(), times.end());
  metrics_->row(row);
  events_->scalars(s.step, metrics_tags_, row);
}

void RunLogs::eval(int64_t step, const EvalResult& r, double wall_s) {
  std::vector<double> row = {double(step),    double(r.episodes), r.success_final,
                             r.success_any,   r.mean_return,      wall_s,
                             r.progress_mean, r.progress_final};
  eval_->row(row);
  events_->scalars(step, eval_tags_, row);
}

void RunLogs::sizes(TrainerState& state) const {
  state.metrics_rows = metrics_->rows();
  state.eval_rows = eval_->rows();
}

}  // namespace lagea::experiments

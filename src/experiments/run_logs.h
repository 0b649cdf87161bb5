// A run's logs of numbers: metrics.csv (one row per episode: its return and success, the means of
// SAC's and the method's statistics over its updates, the feedback counts at its end, steps/s, the
// time per env step of each stage), eval.csv (one row per evaluation), and the same rows as scalars
// in this session's TensorBoard event file (tags by scalar_tags.h), which starts with the config as
// text. A resumed run cuts the CSVs back to the checkpoint's rows and the earlier event files to
// the checkpoint's steps.
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "experiments/evaluate.h"
#include "experiments/event_file.h"
#include "experiments/run_dir.h"
#include "experiments/trainer_state.h"

namespace lagea::experiments {

class RunLogs {
 public:
  // `stat_columns`: the method's columns (means over an episode's updates); `count_columns`:
  // the feedback channel's (values at the episode's end, none without feedback);
  // `config_toml`: the run's config.toml. New logs (earlier event files removed), or with
  // `state`, the logs of a resumed run cut back to state.metrics_rows / eval_rows and its step.
  RunLogs(const RunDir& dir, const std::vector<std::string>& stat_columns,
          const std::vector<std::string>& count_columns, const std::string& config_toml,
          const TrainerState* state = nullptr);

  // The finished episode of `state`, which took `seconds` of wall time; `counts` its
  // count_columns values, `times` its StageClock::columns() values.
  void episode(const TrainerState& state, double seconds, std::span<const double> counts,
               const std::vector<double>& times);
  void eval(int64_t step, const EvalResult& result, double wall_s);
  // Current rows, for a checkpoint.
  void sizes(TrainerState& state) const;

 private:
  std::unique_ptr<CsvLog> metrics_, eval_;
  std::vector<std::string> metrics_tags_, eval_tags_;  // per column; "" for the step
  std::unique_ptr<EventFile> events_;
};

}  // namespace lagea::experiments

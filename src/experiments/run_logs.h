// A run's two CSV logs: metrics.csv (one row per episode: its return and success, the means of
// SAC's and the method's statistics over its updates, the feedback counts, steps/s, the time per
// env step of each stage) and eval.csv (one row per evaluation). A resumed run cuts both back to
// the checkpoint's sizes.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "experiments/evaluate.h"
#include "experiments/run_dir.h"
#include "experiments/trainer_state.h"

namespace lagea::experiments {

class RunLogs {
 public:
  // `stat_columns`: the method's columns, then the feedback channel's. New logs, or with
  // `state`, the logs of a resumed run cut back to state.metrics_bytes / eval_bytes.
  RunLogs(const RunDir& dir, const std::vector<std::string>& stat_columns,
          const TrainerState* state = nullptr);

  // The finished episode of `state`, which took `seconds` of wall time; `times` its
  // StageClock::columns() values.
  void episode(const TrainerState& state, double seconds, const std::vector<double>& times);
  void eval(int64_t step, const EvalResult& result, double wall_s);
  // Current sizes, for a checkpoint.
  void sizes(TrainerState& state) const;

 private:
  std::unique_ptr<CsvLog> metrics_, eval_;
};

}  // namespace lagea::experiments

// A benchmark's scores under each success protocol, and the paper's table of them: tasks x
// methods, success % as mean (population std) over seeds, and an Average row.
#pragma once

#include <string>
#include <vector>

#include "experiments/report_document.h"
#include "experiments/report_runs.h"
#include "experiments/report_stats.h"

namespace lagea::experiments {

// Which success an evaluation counts: at its episode's final step (the paper's and FuRL's
// protocol), or at any step of it (Meta-World's own).
enum class Protocol { final_step, any_step };
inline constexpr Protocol kProtocols[] = {Protocol::final_step, Protocol::any_step};

// "final-step success (the paper's and FuRL's protocol)", ...
std::string protocol_label(Protocol p);
// A finished run's last evaluation under protocol `p` (summary.json).
double final_score(const SweepOutcome& run, Protocol p);
// The finished runs' final scores of `method`: (benchmark tasks x seeds).
TaskScores task_scores(const Benchmark& b, const std::string& method, Protocol p);

// The paper's table under `p`: "| Task | m1 | m2 |", a row per task, then Average (each seed's
// mean over tasks, for the seeds that finished every task, then mean (std) of those).
Table success_table(const Benchmark& b, Protocol p);
// What a sweep's results.md holds: both protocols' tables with their captions, and how many
// runs finished with their summed training wall-clock.
std::vector<Block> results_blocks(const Benchmark& b);

}  // namespace lagea::experiments

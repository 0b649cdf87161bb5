#include "experiments/report_scores.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>

namespace lagea::experiments {
namespace {

// "66.7 (47.1)": success % as mean (std); "–" when no run finished.
std::string cell(const std::vector<double>& successes) {
  if (successes.empty()) return "–";
  return fmt::format("{:.1f} ({:.1f})", 100 * mean(successes), 100 * population_std(successes));
}

size_t task_index(const Benchmark& b, const std::string& task) {
  return std::find(b.tasks.begin(), b.tasks.end(), task) - b.tasks.begin();
}

// Each seed's mean over tasks, for the seeds that finished every task, as the paper averages.
std::vector<double> seed_averages(const Benchmark& b, const std::string& method, Protocol p) {
  std::map<int64_t, std::vector<double>> per_seed;
  for (const auto& r : b.runs) {
    const SweepOutcome& o = r.outcome;
    if (o.finished && o.run.method == method) per_seed[o.run.seed].push_back(final_score(o, p));
  }
  std::vector<double> averages;
  for (const auto& [seed, values] : per_seed) {
    if (values.size() == b.tasks.size()) averages.push_back(mean(values));
  }
  return averages;
}

std::string caption(const Benchmark& b, Protocol p) {
  return fmt::format(
      "{} (%) of the last evaluation after {} env steps, {} goal, mean (population std) over "
      "seeds {}.",
      protocol_label(p), b.steps, b.variant, fmt::join(b.seeds, ", "));
}

}  // namespace

std::string protocol_label(Protocol p) {
  return p == Protocol::final_step ? "Final-step success (the paper's and FuRL's protocol)"
                                   : "Any-step success (Meta-World's own protocol)";
}

double final_score(const SweepOutcome& o, Protocol p) {
  return p == Protocol::final_step ? o.success : o.success_any;
}

TaskScores task_scores(const Benchmark& b, const std::string& method, Protocol p) {
  TaskScores scores(b.tasks.size());
  for (const auto& r : b.runs) {
    const SweepOutcome& o = r.outcome;
    if (o.finished && o.run.method == method) {
      scores[task_index(b, o.run.task)].push_back(final_score(o, p));
    }
  }
  return scores;
}

Table success_table(const Benchmark& b, Protocol p) {
  Table t{{"Task"}, {}};
  t.header.insert(t.header.end(), b.methods.begin(), b.methods.end());
  std::vector<TaskScores> scores;
  for (const auto& m : b.methods) scores.push_back(task_scores(b, m, p));
  for (size_t i = 0; i < b.tasks.size(); ++i) {
    std::vector<std::string> row = {b.tasks[i]};
    for (const auto& s : scores) row.push_back(cell(s[i]));
    t.rows.push_back(row);
  }
  std::vector<std::string> average = {"Average"};
  for (const auto& m : b.methods) average.push_back(cell(seed_averages(b, m, p)));
  t.rows.push_back(average);
  return t;
}

std::vector<Block> results_blocks(const Benchmark& b) {
  std::vector<Block> blocks;
  for (Protocol p : kProtocols) {
    blocks.push_back(Paragraph{caption(b, p)});
    blocks.push_back(success_table(b, p));
  }
  double wall = 0;
  size_t finished = 0;
  std::vector<std::string> unfinished;  // each with the step of its last evaluation
  for (const auto& r : b.runs) {
    if (r.outcome.finished) {
      wall += r.outcome.wall_s, ++finished;
    } else if (!r.evals.step.empty()) {
      unfinished.push_back(fmt::format("{} on {} seed {} at {:.0f} steps", r.outcome.run.method,
                                       r.outcome.run.task, r.outcome.run.seed,
                                       r.evals.step.back()));
    }
  }
  std::string text = fmt::format("{} of {} runs finished; summed training wall-clock {:.1f} h.",
                                 finished, b.runs.size(), wall / 3600);
  if (!unfinished.empty()) {
    text += fmt::format(" Evaluated so far, not finished: {}.", fmt::join(unfinished, "; "));
  }
  blocks.push_back(Paragraph{text});
  return blocks;
}

}  // namespace lagea::experiments

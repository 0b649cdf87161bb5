#include "experiments/report_aggregates.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace lagea::experiments {
namespace {

std::string interval_text(const Interval& i, double scale, int digits) {
  if (std::isnan(i.point)) return "–";
  return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", scale * i.point, digits, scale * i.lo, digits,
                     scale * i.hi, digits);
}

size_t runs_in(const TaskScores& scores) {
  size_t n = 0;
  for (const auto& task : scores) n += task.size();
  return n;
}

// A method's evaluations on a task: step -> success of each seed evaluated there.
std::map<double, std::vector<double>> evaluations(const Benchmark& b, const std::string& task,
                                                  const std::string& method, Protocol p) {
  std::map<double, std::vector<double>> at;
  for (const auto& r : b.runs) {
    if (r.outcome.run.task != task || r.outcome.run.method != method) continue;
    const auto& success = p == Protocol::final_step ? r.evals.success : r.evals.success_any;
    for (size_t i = 0; i < r.evals.step.size(); ++i) at[r.evals.step[i]].push_back(success[i]);
  }
  return at;
}

std::string seed_word(int n) { return n == 1 ? "seed" : "seeds"; }

}  // namespace

std::vector<MethodAggregate> method_aggregates(const Benchmark& b, Protocol p,
                                               const BootstrapOptions& o, Rng& rng) {
  std::vector<MethodAggregate> out;
  for (const auto& m : b.methods) {
    TaskScores scores = task_scores(b, m, p);
    MethodAggregate a{m, runs_in(scores), {}, {}};
    if (a.runs) {
      a.iqm = stratified_bootstrap(scores, interquartile_mean, o, rng);
      a.mean = stratified_bootstrap(scores, mean, o, rng);
    } else {
      a.iqm.point = a.mean.point = std::nan("");
    }
    out.push_back(a);
  }
  return out;
}

Table aggregate_table(const std::vector<MethodAggregate>& aggregates) {
  Table t{{"Method", "runs", "IQM [95 % CI]", "mean [95 % CI]"}, {}};
  for (const auto& a : aggregates) {
    t.rows.push_back({a.method, std::to_string(a.runs), interval_text(a.iqm, 100, 1),
                      interval_text(a.mean, 100, 1)});
  }
  return t;
}

std::vector<Improvement> improvements(const Benchmark& b, Protocol p, const BootstrapOptions& o,
                                      Rng& rng) {
  std::vector<TaskScores> scores;
  for (const auto& m : b.methods) scores.push_back(task_scores(b, m, p));
  std::vector<Improvement> out;
  for (size_t x = 0; x < b.methods.size(); ++x) {
    for (size_t y = 0; y < b.methods.size(); ++y) {
      if (x == y) continue;
      Interval pi{std::nan(""), 0, 0};
      if (!std::isnan(probability_of_improvement(scores[x], scores[y]))) {
        pi = probability_of_improvement_ci(scores[x], scores[y], o, rng);
      }
      out.push_back({b.methods[x], b.methods[y], pi});
    }
  }
  return out;
}

Table improvement_table(const Benchmark& b, const std::vector<Improvement>& improvements) {
  Table t{{"P(row > column)"}, {}};
  t.header.insert(t.header.end(), b.methods.begin(), b.methods.end());
  for (const auto& x : b.methods) {
    std::vector<std::string> row = {x};
    for (const auto& y : b.methods) {
      std::string text = "–";
      for (const auto& i : improvements) {
        if (i.x == x && i.y == y) text = interval_text(i.p, 1, 2);
      }
      row.push_back(text);
    }
    t.rows.push_back(row);
  }
  return t;
}

std::vector<Profile> profiles(const Benchmark& b, Protocol p, const std::vector<double>& thresholds,
                              const BootstrapOptions& o, Rng& rng) {
  std::vector<Profile> out;
  for (const auto& m : b.methods) {
    TaskScores scores = task_scores(b, m, p);
    if (!runs_in(scores)) continue;
    out.push_back({m, thresholds, performance_profile(scores, thresholds, o, rng)});
  }
  return out;
}

Table profile_table(const std::vector<Profile>& profiles) {
  Table t{{"Method"}, {}};
  if (profiles.empty()) return t;
  for (double tau : profiles[0].thresholds) t.header.push_back(fmt::format("τ = {:.2f}", tau));
  for (const auto& pr : profiles) {
    std::vector<std::string> row = {pr.method};
    for (const auto& f : pr.fraction) row.push_back(interval_text(f, 1, 2));
    t.rows.push_back(row);
  }
  return t;
}

std::vector<LearningCurve> learning_curves(const Benchmark& b, Protocol p,
                                           const BootstrapOptions& o, Rng& rng) {
  std::vector<LearningCurve> out;
  for (const auto& task : b.tasks) {
    for (const auto& m : b.methods) {
      LearningCurve c{task, m, {}, {}, {}};
      for (const auto& [step, values] : evaluations(b, task, m, p)) {
        c.step.push_back(step);
        c.success.push_back(stratified_bootstrap({values}, mean, o, rng));
        c.seeds.push_back(static_cast<int>(values.size()));
      }
      if (!c.step.empty()) out.push_back(std::move(c));
    }
  }
  return out;
}

std::string seeds_text(const LearningCurve& c) {
  if (c.seeds.empty()) return "no seeds";
  // runs of equal counts: (count, last step with it)
  std::vector<std::pair<int, double>> spans;
  for (size_t i = 0; i < c.seeds.size(); ++i) {
    if (spans.empty() || spans.back().first != c.seeds[i]) spans.emplace_back(c.seeds[i], 0);
    spans.back().second = c.step[i];
  }
  if (spans.size() == 1) return fmt::format("{} {}", spans[0].first, seed_word(spans[0].first));
  if (spans.size() > 3) {
    auto [lo, hi] = std::minmax_element(c.seeds.begin(), c.seeds.end());
    return fmt::format("{}–{} seeds", *lo, *hi);
  }
  std::string text = fmt::format("{} {} to {:g}k", spans[0].first, seed_word(spans[0].first),
                                 spans[0].second / 1e3);
  for (size_t i = 1; i + 1 < spans.size(); ++i) {
    text += fmt::format(", {} to {:g}k", spans[i].first, spans[i].second / 1e3);
  }
  return text + fmt::format(", then {}", spans.back().first);
}

}  // namespace lagea::experiments

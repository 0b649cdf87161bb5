#include "experiments/report_convergence.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/report_provenance.h"

namespace lagea::experiments {

std::vector<RunConvergence> convergence(const Benchmark& b, const ConvergenceRule& rule) {
  std::vector<RunConvergence> out;
  for (const auto& r : b.runs) {
    RunConvergence c{&r, converged_at(r.evals.success, rule), 0, 0};
    if (c.eval >= 0) c.step = r.evals.step[c.eval], c.wall_s = r.evals.wall_s[c.eval];
    out.push_back(c);
  }
  return out;
}

std::string convergence_definition(const Benchmark& b, const ConvergenceRule& rule) {
  return fmt::format(
      "A run converged at the first evaluation from which its final-step success stays at or "
      "above {:.2f} for {} evaluations in a row (a run with fewer evaluations left has not "
      "converged); its env steps and wall-clock are that evaluation's (eval.csv `step` and "
      "`wall_s`, the training's wall-clock including earlier sessions of a resumed run). "
      "Measured on: {}.",
      rule.threshold, rule.evaluations, machines(b));
}

Table convergence_summary(const Benchmark& b, const std::vector<RunConvergence>& runs) {
  Table t{{"Task", "Method", "converged", "env steps (mean)", "wall-clock min (mean)"}, {}};
  for (const auto& task : b.tasks) {
    for (const auto& method : b.methods) {
      int evaluated = 0, converged = 0;
      double steps = 0, wall = 0;
      for (const auto& c : runs) {
        const SweepRun& r = c.run->outcome.run;
        if (r.task != task || r.method != method || c.run->evals.step.empty()) continue;
        ++evaluated;
        if (c.eval >= 0) ++converged, steps += c.step, wall += c.wall_s;
      }
      if (!evaluated) continue;
      bool any = converged > 0;
      t.rows.push_back({task, method, fmt::format("{} of {}", converged, evaluated),
                        any ? fmt::format("{:.0f}", steps / converged) : "–",
                        any ? fmt::format("{:.1f}", wall / converged / 60) : "–"});
    }
  }
  return t;
}

Table convergence_table(const std::vector<RunConvergence>& runs) {
  Table t{{"Task", "Method", "Seed", "evaluations", "converged at env step", "wall-clock min"}, {}};
  for (const auto& c : runs) {
    const SweepRun& r = c.run->outcome.run;
    bool ok = c.eval >= 0;
    t.rows.push_back({r.task, r.method, std::to_string(r.seed),
                      std::to_string(c.run->evals.step.size()),
                      ok ? fmt::format("{:.0f}", c.step) : "not converged",
                      ok ? fmt::format("{:.1f}", c.wall_s / 60) : "–"});
  }
  return t;
}

}  // namespace lagea::experiments

#include "experiments/report.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "core/files.h"
#include "experiments/report_aggregates.h"
#include "experiments/report_convergence.h"
#include "experiments/report_document.h"
#include "experiments/report_figures.h"
#include "experiments/report_provenance.h"
#include "experiments/report_viewpoints.h"
#include "experiments/run_dir.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

// Thresholds 0, step, ..., 1: the profile figure's (fine, so the steps of few runs show).
std::vector<double> grid(double step) {
  std::vector<double> out;
  for (int i = 0; i * step <= 1 + 1e-9; ++i) out.push_back(i * step);
  return out;
}

void append(std::vector<Block>& to, std::vector<Block> blocks) {
  to.insert(to.end(), std::make_move_iterator(blocks.begin()),
            std::make_move_iterator(blocks.end()));
}

std::vector<Block> provenance_section(const Benchmark& b) {
  return {
      Heading{2, "What produced the numbers"},
      Paragraph{
          "Per method, from each run's config.toml, summary.json and where.jsonl. "
          "\"env steps\" is each run's training budget; \"build\" the commit each "
          "session ran (`git describe`, `-dirty` for uncommitted changes); \"--set overrides\" the "
          "sweep's config changes from the defaults (config.toml has every value)."},
      provenance_table(b), Paragraph{"Machines: " + machines(b) + "."}};
}

std::vector<Block> aggregate_section(const Benchmark& b, const ReportOptions& o, Rng& rng,
                                     const fs::path& figures) {
  std::vector<Block> blocks = {
      Heading{2, "IQM and mean over all task × seed runs"},
      Paragraph{fmt::format(
          "Each method's last-evaluation success pooled over tasks and seeds. IQM = the mean of "
          "the middle 50 % of the pooled scores (25 % trimmed each side, the values at the cuts "
          "weighted by the fraction inside). CIs: {:.0f} % percentile intervals of {} stratified "
          "bootstrap resamples (each task's seeds drawn with replacement), Rng seed {}.",
          100 * o.bootstrap.confidence, o.bootstrap.reps, o.seed)}};
  std::vector<MethodAggregate> per_protocol[2];
  for (Protocol p : kProtocols) {
    auto& a = per_protocol[p == Protocol::any_step];
    a = method_aggregates(b, p, o.bootstrap, rng);
    blocks.push_back(Paragraph{protocol_label(p) + ", %:"});
    blocks.push_back(aggregate_table(a));
  }
  fs::path png = figures / "aggregates.png";
  draw_aggregates(per_protocol[0], per_protocol[1], png);
  blocks.push_back(Figure{png, "IQM and mean success with 95 % CIs, both protocols."});
  return blocks;
}

std::vector<Block> improvement_section(const Benchmark& b, const ReportOptions& o, Rng& rng,
                                       const fs::path& figures) {
  auto pi = improvements(b, Protocol::final_step, o.bootstrap, rng);
  fs::path png = figures / "improvement.png";
  draw_improvements(pi, b.methods, png);
  return {Heading{2, "Probability of improvement"},
          Paragraph{"P(X > Y) = the mean over tasks of the Mann-Whitney U statistic of X's seeds "
                    "against Y's over m n (a tie counts 1/2): the chance that a run of X on a "
                    "random task beats a run of Y. Final-step success; CIs by the stratified "
                    "bootstrap of both methods' runs."},
          improvement_table(b, pi), Figure{png, "P(X > Y) with 95 % CIs; 0.5 is no difference."}};
}

std::vector<Block> profile_section(const Benchmark& b, const ReportOptions& o, Rng& rng,
                                   const fs::path& figures) {
  fs::path png = figures / "profiles.png";
  draw_profiles(profiles(b, Protocol::final_step, grid(0.02), o.bootstrap, rng), png);
  return {Heading{2, "Performance profiles"},
          Paragraph{"The fraction of task × seed runs whose final-step success is above each "
                    "threshold τ (score > τ, as rliable), with its stratified-bootstrap CI."},
          profile_table(profiles(b, Protocol::final_step, {0, 0.25, 0.5, 0.75}, o.bootstrap, rng)),
          Figure{png, "Performance profiles with 95 % CI bands."}};
}

std::vector<Block> curves_section(const Benchmark& b, const ReportOptions& o, Rng& rng,
                                  const fs::path& figures) {
  std::vector<Block> blocks = {
      Heading{2, "Learning curves"},
      Paragraph{"Per task and method: evaluation success (eval.csv: `success` at the episode's "
                "final step, `success_any` at any step) at each evaluation step, the mean over "
                "the seeds evaluated there with the percentile bootstrap CI of that mean (seeds "
                "drawn with replacement). Final-step first, then any-step."}};
  for (Protocol p : kProtocols) {
    const bool any = p == Protocol::any_step;
    fs::path png = figures / (any ? "learning_curves_any_step.png" : "learning_curves.png");
    draw_learning_curves(b.tasks, b.methods, learning_curves(b, p, o.bootstrap, rng),
                         any ? "any-step" : "final-step", png);
    blocks.push_back(Figure{png, protocol_label(p) + ": learning curves per task, mean and 95 % "
                                                     "CI band over seeds."});
  }
  return blocks;
}

std::vector<Block> convergence_section(const Benchmark& b, const ReportOptions& o) {
  auto runs = convergence(b, o.convergence);
  return {Heading{2, "Steps and wall-clock to convergence"},
          Paragraph{convergence_definition(b, o.convergence)}, convergence_summary(b, runs),
          convergence_table(runs)};
}

template <typename Predicate>
bool any_of_runs(const Benchmark& b, Predicate p) {
  return std::any_of(b.runs.begin(), b.runs.end(), p);
}

// The benchmark cut to the tasks on which every method has a finished run, so that statistics
// across methods compare them on the same tasks while a sweep is under way; `left_out` gets the
// other tasks.
Benchmark finished_by_every_method(const Benchmark& b, std::vector<std::string>& left_out) {
  Benchmark common = b;
  common.tasks.clear();
  for (const auto& task : b.tasks) {
    const bool every = std::all_of(b.methods.begin(), b.methods.end(), [&](const auto& m) {
      return any_of_runs(b, [&](const ReportRun& r) {
        return r.outcome.finished && r.outcome.run.task == task && r.outcome.run.method == m;
      });
    });
    (every ? common.tasks : left_out).push_back(task);
  }
  std::erase_if(common.runs, [&](const ReportRun& r) {
    return std::find(common.tasks.begin(), common.tasks.end(), r.outcome.run.task) ==
           common.tasks.end();
  });
  return common;
}

// IQM and mean, P(improvement) and profiles, over the tasks every method has finished.
std::vector<Block> across_methods_sections(const Benchmark& b, const ReportOptions& o, Rng& rng,
                                           const fs::path& figures) {
  std::vector<std::string> left_out;
  const Benchmark common = finished_by_every_method(b, left_out);
  if (common.tasks.empty()) {
    return {
        Paragraph{"No task has a finished run of every method yet: no statistics across "
                  "methods."}};
  }
  std::vector<Block> blocks;
  if (!left_out.empty()) {
    blocks.push_back(Paragraph{fmt::format(
        "The statistics across methods below pool the tasks on which every method has a "
        "finished run: {}. Left out until then: {}.",
        fmt::join(common.tasks, ", "), fmt::join(left_out, ", "))});
  }
  append(blocks, aggregate_section(common, o, rng, figures));
  append(blocks, improvement_section(common, o, rng, figures));
  append(blocks, profile_section(common, o, rng, figures));
  return blocks;
}

Document report_document(const Benchmark& b, const ReportOptions& o, const fs::path& figures) {
  Rng rng(o.seed);
  Document doc;
  doc.blocks = {
      Heading{1, fmt::format("lagea report: {} × {} × seeds {}", fmt::join(b.methods, ", "),
                             fmt::join(b.tasks, ", "), fmt::join(b.seeds, ", "))}};
  append(doc.blocks, provenance_section(b));
  doc.blocks.push_back(Heading{2, "Success per task"});
  append(doc.blocks, results_blocks(b));
  append(doc.blocks, viewpoint_section(b));
  // the statistics and figures of no runs would be empty: a sweep reported while it runs
  if (any_of_runs(b, [](const ReportRun& r) { return r.outcome.finished; })) {
    append(doc.blocks, across_methods_sections(b, o, rng, figures));
  } else {
    doc.blocks.push_back(Paragraph{"No run has finished yet: no statistics over runs."});
  }
  if (any_of_runs(b, [](const ReportRun& r) { return !r.evals.step.empty(); })) {
    append(doc.blocks, curves_section(b, o, rng, figures));
    append(doc.blocks, convergence_section(b, o));
  } else {
    doc.blocks.push_back(
        Paragraph{"No run has evaluations (eval.csv) yet, or the runs come "
                  "from a results.csv: no learning curves or convergence."});
  }
  return doc;
}

}  // namespace

ReportFiles write_report(const Benchmark& b, const ReportOptions& options, const fs::path& out) {
  fs::create_directories(out / "figures");
  Document doc = report_document(b, options, out / "figures");
  ReportFiles files{out / "report.md", out / "report.html"};
  write_file_atomic(files.markdown, to_markdown(doc, out));
  write_file_atomic(files.html, to_html(doc));
  return files;
}

std::string results_markdown(const Benchmark& b) {
  return to_markdown(Document{results_blocks(b)}, ".");
}

}  // namespace lagea::experiments

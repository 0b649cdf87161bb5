#include <fmt/format.h>

#include "cli/command.h"
#include "experiments/report.h"

namespace lagea::cli {

namespace {

struct ReportFlags {
  std::vector<std::string> dirs;
  std::string out;
  experiments::ReportOptions options;
};

void add_options(CLI::App& sub, ReportFlags& f) {
  experiments::ReportOptions& o = f.options;
  sub.add_option("dirs", f.dirs,
                 "experiment (experiment.toml) or sweep (sweep.json) directories, run directories, "
                 "or directories of runs")
      ->required();
  sub.add_option("--out", f.out, "report directory: report.md, report.html, figures/")->required();
  sub.add_option("--bootstrap-reps", o.bootstrap.reps, "stratified bootstrap resamples per CI")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_option("--confidence", o.bootstrap.confidence, "CI level")
      ->check(CLI::Range(0.5, 0.999))
      ->capture_default_str();
  sub.add_option("--converge-threshold", o.convergence.threshold,
                 "final-step success an evaluation must reach to count towards convergence")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub.add_option("--converge-evals", o.convergence.evaluations,
                 "evaluations in a row at or above it that make a run converged")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_option("--seed", o.seed, "the bootstrap's random seed")->capture_default_str();
}

}  // namespace

Command report_command() {
  return {"report",
          "Markdown + self-contained HTML report of sweeps or runs: the paper's table, IQM/mean "
          "with bootstrap CIs, P(improvement), profiles, curves, convergence",
          [](CLI::App& sub) {
            auto flags = std::make_shared<ReportFlags>();
            add_options(sub, *flags);
            return [flags]() -> nlohmann::json {
              auto bench = experiments::load_benchmark({flags->dirs.begin(), flags->dirs.end()});
              auto files = experiments::write_report(bench, flags->options, flags->out);
              fmt::print("{} runs ({} methods x {} tasks): wrote {} and {}\n", bench.runs.size(),
                         bench.methods.size(), bench.tasks.size(), files.markdown.string(),
                         files.html.string());
              return {{"runs", bench.runs.size()},
                      {"markdown", files.markdown.string()},
                      {"html", files.html.string()}};
            };
          }};
}

}  // namespace lagea::cli

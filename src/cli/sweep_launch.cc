#include "cli/sweep_launch.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/files.h"
#include "experiments/report.h"
#include "experiments/run_dir.h"
#include "experiments/sweep_plan_file.h"

namespace lagea::cli {

namespace fs = std::filesystem;
using experiments::SweepPlan;

void add_launch_options(CLI::App& sub, LaunchFlags& f) {
  experiments::SlurmOptions& s = f.slurm;
  sub.add_option("--launcher", f.launcher,
                 "local: child processes here; slurm: one sbatch job array, a task per run")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  sub.add_flag("--dry-run", f.dry_run, "slurm: print the sbatch script, submit nothing");
  sub.add_option("--cpus-per-task", s.cpus_per_task, "slurm: CPUs per run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_option("--time", s.time, "slurm: time limit per run, e.g. 12:00:00");
  sub.add_option("--mem", s.mem, "slurm: memory per run, e.g. 8G");
  sub.add_option("--partition", s.partition, "slurm: partition");
  sub.add_option("--account", s.account, "slurm: account to charge");
  sub.add_option("--sbatch", s.sbatch_lines,
                 "slurm: another #SBATCH option, e.g. --sbatch=--qos=long (repeatable)");
  sub.add_option("--warn-before", s.warn_s,
                 "slurm: seconds before the time limit to checkpoint and requeue (SIGUSR1)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

nlohmann::json submit_to_slurm(SweepPlan p, const LaunchFlags& f) {
  p.out = fs::absolute(p.out);  // the array tasks may start in another directory
  if (f.dry_run) {
    experiments::check_sweep_plan(p);
    experiments::check_saved_plan(p);
    fmt::print("{}", experiments::slurm_script(p, f.slurm, experiments::unfinished_runs(p)));
    return {};
  }
  std::string job = experiments::submit_sweep(p, f.slurm);
  if (job.empty()) {
    fmt::print("every run of sweep {} is finished: nothing to submit (--report-only tabulates)\n",
               p.out.string());
    return {{"out", p.out.string()}, {"job_id", nullptr}};
  }
  fmt::print(
      "submitted job array {} for sweep {} (script {})\n"
      "follow it: lagea sweep --status {}\n"
      "then tabulate: lagea sweep --report-only --out {}\n",
      job, p.out.string(), (p.out / "sweep.sbatch").string(), p.out.string(), p.out.string());
  return {{"out", p.out.string()}, {"job_id", job}};
}

nlohmann::json write_results(const SweepPlan& p, bool stopped) {
  experiments::Benchmark bench = experiments::load_sweep(p);
  std::vector<experiments::SweepOutcome> outcomes;
  for (const auto& r : bench.runs) outcomes.push_back(r.outcome);
  auto md = experiments::results_markdown(bench);
  write_file_atomic(p.out / "results.md", md);
  write_file_atomic(p.out / "results.csv", experiments::sweep_csv(outcomes));
  fmt::print("\n{}\nwrote {} and {}\n", md, (p.out / "results.md").string(),
             (p.out / "results.csv").string());
  return {{"out", p.out.string()}, {"runs", outcomes.size()}, {"interrupted", stopped}};
}

void write_report_or_note(const std::vector<fs::path>& dirs, const fs::path& out) {
  try {
    auto files = experiments::write_report(experiments::load_benchmark(dirs), {}, out);
    fmt::print("wrote {} and {}\n", files.markdown.string(), files.html.string());
  } catch (const Error& e) {
    fmt::print(stderr,
               "lagea: note: report not written ({}); `lagea report {} --out {}` writes it\n",
               e.what(), dirs.front().string(), out.string());
  }
}

nlohmann::json write_results_and_report(const SweepPlan& p, bool stopped) {
  nlohmann::json j = write_results(p, stopped);
  write_report_or_note({p.out}, p.out / "report");
  return j;
}

}  // namespace lagea::cli

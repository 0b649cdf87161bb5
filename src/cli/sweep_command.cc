#include <fmt/format.h>

#include "cli/command.h"
#include "core/error.h"
#include "experiments/report.h"
#include "experiments/run_dir.h"
#include "experiments/slurm.h"
#include "experiments/sweep.h"
#include "experiments/sweep_plan_file.h"
#include "experiments/sweep_status.h"
#include "shaping/methods.h"

namespace lagea::cli {

namespace {

namespace fs = std::filesystem;
using experiments::SlurmOptions;
using experiments::SweepPlan;

struct SweepFlags {
  SweepPlan plan;
  SlurmOptions slurm;
  std::string launcher = "local";
  bool report_only = false, dry_run = false;
  std::string status_dir, array_task_dir;
  CLI::Option* steps = nullptr;
};

void add_plan_options(CLI::App& sub, SweepFlags& f) {
  SweepPlan& p = f.plan;
  // every method of the table on five fixed-goal tasks (the paper's hard MT10 ones)
  p.methods = shaping::method_names();
  p.tasks = {"drawer-close", "button-press-topdown", "door-open", "drawer-open", "window-open"};
  p.seeds = {1, 2, 3};
  p.out = "runs/sweep";
  sub.add_option("--methods", p.methods, "comma-separated methods")
      ->delimiter(',')
      ->capture_default_str();
  sub.add_option("--tasks", p.tasks, "comma-separated tasks")
      ->delimiter(',')
      ->capture_default_str();
  sub.add_option("--seeds", p.seeds, "comma-separated run seeds")
      ->delimiter(',')
      ->capture_default_str();
  sub.add_option("--variant", p.variant, "fixed|random")->capture_default_str();
  f.steps = sub.add_option("--steps", p.steps, "env steps per run (required to train)");
  sub.add_option("--jobs", p.jobs, "runs at a time, one libtorch thread each (local launcher)")
      ->capture_default_str();
  sub.add_option("--out", p.out, "sweep directory (rerun to continue)")->capture_default_str();
  sub.add_option("--set", p.sets, "key=value config override for every run");
  sub.add_flag("--report-only", f.report_only, "train nothing: tabulate the runs already finished");
}

void add_slurm_options(CLI::App& sub, SweepFlags& f) {
  SlurmOptions& s = f.slurm;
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
  sub.add_option("--status", f.status_dir,
                 "print where each run of the sweep in DIR stands (and its Slurm job), train "
                 "nothing");
  // what each Slurm array task runs; not for people
  sub.add_option("--array-task", f.array_task_dir, "")->group("");
}

SweepPlan saved_plan(const fs::path& dir, const char* flag) {
  auto plan = experiments::load_plan(dir);
  if (!plan) fail("{}: '{}' holds no sweep plan (sweep.json)", flag, dir.string());
  return *plan;
}

// results.md and results.csv, then the full report in <out>/report, which a missing gnuplot
// only skips (with a note): the tables never depend on it.
nlohmann::json write_results(const SweepPlan& p, bool stopped) {
  experiments::Benchmark bench = experiments::load_sweep(p);
  std::vector<experiments::SweepOutcome> outcomes;
  for (const auto& r : bench.runs) outcomes.push_back(r.outcome);
  auto md = experiments::results_markdown(bench);
  experiments::write_file_atomic(p.out / "results.md", md);
  experiments::write_file_atomic(p.out / "results.csv", experiments::sweep_csv(outcomes));
  fmt::print("\n{}\nwrote {} and {}\n", md, (p.out / "results.md").string(),
             (p.out / "results.csv").string());
  try {
    auto files = experiments::write_report(bench, {}, p.out / "report");
    fmt::print("wrote {} and {}\n", files.markdown.string(), files.html.string());
  } catch (const Error& e) {
    fmt::print(stderr, "lagea: note: report not written ({}); `lagea report {}` writes it\n",
               e.what(), p.out.string());
  }
  // "interrupted": main exits with 3, as `lagea train` does when stopped
  return {{"out", p.out.string()}, {"runs", outcomes.size()}, {"interrupted", stopped}};
}

nlohmann::json submit_to_slurm(SweepPlan p, const SlurmOptions& slurm, bool dry_run) {
  p.out = fs::absolute(p.out);  // the array tasks may start in another directory
  if (dry_run) {
    experiments::check_sweep_plan(p);
    experiments::check_saved_plan(p);
    fmt::print("{}", experiments::slurm_script(p, slurm, experiments::unfinished_runs(p)));
    return {};
  }
  std::string job = experiments::submit_sweep(p, slurm);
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

nlohmann::json run(SweepFlags& f) {
  const std::string program = fs::read_symlink("/proc/self/exe").string();
  if (!f.array_task_dir.empty()) {
    experiments::run_array_task(f.array_task_dir, program);  // returns only if nothing to do
    return {};
  }
  if (!f.status_dir.empty()) {
    return experiments::print_sweep_status(saved_plan(f.status_dir, "--status"));
  }
  SweepPlan& p = f.plan;
  p.program = program;
  if (f.report_only && !fs::is_directory(p.out)) {
    fail("--report-only: there is no sweep directory '{}'", p.out.string());
  }
  if (f.report_only && experiments::load_plan(p.out)) {
    // the plan the directory was made with, not the flags
    return write_results(saved_plan(p.out, "--report-only"), false);
  }
  if (!*f.steps) fail("sweep: --steps is required (env steps per run)");
  if (f.report_only) return write_results(p, false);
  if (f.launcher == "slurm") return submit_to_slurm(p, f.slurm, f.dry_run);
  if (f.dry_run) fail("--dry-run is for --launcher slurm");
  return write_results(p, experiments::run_sweep(p));
}

}  // namespace

Command sweep_command() {
  return {"sweep",
          "learning benchmark: train methods x tasks x seeds (here or as a Slurm job array) and "
          "write results.md, results.csv and the report (report/)",
          [](CLI::App& sub) {
            auto flags = std::make_shared<SweepFlags>();
            add_plan_options(sub, *flags);
            add_slurm_options(sub, *flags);
            return [flags]() -> nlohmann::json { return run(*flags); };
          }};
}

}  // namespace lagea::cli

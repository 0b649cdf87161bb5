#include <fmt/format.h>

#include "cli/command.h"
#include "cli/sweep_launch.h"
#include "core/error.h"
#include "experiments/sweep.h"
#include "experiments/sweep_plan_file.h"
#include "experiments/sweep_status.h"
#include "shaping/methods.h"

namespace lagea::cli {

namespace {

namespace fs = std::filesystem;
using experiments::SweepPlan;

struct SweepFlags {
  SweepPlan plan;
  LaunchFlags launch;
  bool report_only = false;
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

void add_sweep_only_options(CLI::App& sub, SweepFlags& f) {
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
    return write_results_and_report(saved_plan(p.out, "--report-only"), false);
  }
  if (!*f.steps) fail("sweep: --steps is required (env steps per run)");
  if (f.report_only) return write_results_and_report(p, false);
  if (f.launch.launcher == "slurm") return submit_to_slurm(p, f.launch);
  if (f.launch.dry_run) fail("--dry-run is for --launcher slurm");
  return write_results_and_report(p, experiments::run_sweep(p));
}

}  // namespace

Command sweep_command() {
  return {"sweep",
          "learning benchmark: train methods x tasks x seeds (here or as a Slurm job array) and "
          "write results.md, results.csv and the report (report/)",
          [](CLI::App& sub) {
            auto flags = std::make_shared<SweepFlags>();
            add_plan_options(sub, *flags);
            add_launch_options(sub, flags->launch);
            add_sweep_only_options(sub, *flags);
            return [flags]() -> nlohmann::json { return run(*flags); };
          }};
}

}  // namespace lagea::cli

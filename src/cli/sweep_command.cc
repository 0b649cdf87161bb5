#include <fmt/format.h>

#include "cli/command.h"
#include "core/error.h"
#include "experiments/run_dir.h"
#include "experiments/sweep.h"
#include "shaping/methods.h"

namespace lagea::cli {

Command sweep_command() {
  return {
      "sweep",
      "learning benchmark: train methods x tasks x seeds and write results.md and results.csv",
      [](CLI::App& sub) {
        auto p = std::make_shared<experiments::SweepPlan>();
        // every method of the table on five fixed-goal tasks (the paper's hard MT10 ones)
        p->methods = shaping::method_names();
        p->tasks = {"drawer-close", "button-press-topdown", "door-open", "drawer-open",
                    "window-open"};
        p->seeds = {1, 2, 3};
        p->out = "runs/sweep";
        sub.add_option("--methods", p->methods, "comma-separated methods")
            ->delimiter(',')
            ->capture_default_str();
        sub.add_option("--tasks", p->tasks, "comma-separated tasks")
            ->delimiter(',')
            ->capture_default_str();
        sub.add_option("--seeds", p->seeds, "comma-separated run seeds")
            ->delimiter(',')
            ->capture_default_str();
        sub.add_option("--variant", p->variant, "fixed|random")->capture_default_str();
        sub.add_option("--steps", p->steps, "env steps per run")->required();
        sub.add_option("--jobs", p->jobs, "runs at a time, one libtorch thread each")
            ->capture_default_str();
        sub.add_option("--out", p->out, "sweep directory (rerun to continue)")
            ->capture_default_str();
        sub.add_option("--set", p->sets, "key=value config override for every run");
        auto report_only = std::make_shared<bool>(false);
        sub.add_flag("--report-only", *report_only,
                     "train nothing: tabulate the runs already finished");
        return [p, report_only]() -> nlohmann::json {
          p->program = std::filesystem::read_symlink("/proc/self/exe").string();
          if (*report_only && !std::filesystem::is_directory(p->out)) {
            fail("--report-only: there is no sweep directory '{}'", p->out.string());
          }
          bool stopped = !*report_only && experiments::run_sweep(*p);
          auto outcomes = experiments::collect_sweep(*p);
          auto md = experiments::sweep_markdown(*p, outcomes);
          experiments::write_file_atomic(p->out / "results.md", md);
          experiments::write_file_atomic(p->out / "results.csv", experiments::sweep_csv(outcomes));
          fmt::print("\n{}\nwrote {} and {}\n", md, (p->out / "results.md").string(),
                     (p->out / "results.csv").string());
          // "interrupted": main exits with 3, as `lagea train` does when stopped
          return {{"out", p->out.string()}, {"runs", outcomes.size()}, {"interrupted", stopped}};
        };
      }};
}

}  // namespace lagea::cli

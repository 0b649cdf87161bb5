#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/command.h"
#include "cli/sweep_launch.h"
#include "core/error.h"
#include "core/files.h"
#include "experiments/experiment_spec.h"
#include "experiments/run_dir.h"

namespace lagea::cli {

namespace {

namespace fs = std::filesystem;
using experiments::ExperimentSpec;

struct ExperimentFlags {
  std::string specs = LAGEA_EXPERIMENTS_DIR;  // the repository's experiments/
  std::string name, out;
  int64_t steps = 0;  // 0: the spec's
  std::vector<int64_t> seeds;
  std::vector<std::string> tasks, sets, params;
  int jobs = experiments::SweepPlan{}.jobs;
  LaunchFlags launch;
  CLI::App *list = nullptr, *run = nullptr;
};

void add_run_options(CLI::App& run, ExperimentFlags& f) {
  run.add_option("name", f.name, "the experiment (lagea experiment list)")->required();
  run.add_option("--steps", f.steps, "env steps per run instead of the spec's (the paper's)")
      ->check(CLI::PositiveNumber);
  run.add_option("--seeds", f.seeds, "comma-separated seeds instead of the spec's")->delimiter(',');
  run.add_option("--tasks", f.tasks, "comma-separated tasks instead of the spec's (every arm)")
      ->delimiter(',');
  run.add_option("--set", f.sets, "KEY=VALUE override of every run, after the spec's (repeatable)");
  run.add_option("--param", f.params,
                 "NAME=VALUE of a spec parameter, e.g. an external model's endpoint (repeatable; "
                 "lagea experiment list names them)");
  run.add_option("--jobs", f.jobs, "runs at a time, one libtorch thread each (local launcher)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  run.add_option("--out", f.out, "experiment directory (default runs/NAME; rerun to continue)");
  add_launch_options(run, f.launch);
}

size_t runs_of(const ExperimentSpec& s) {
  size_t runs = 0;
  for (const auto& arm : s.arms) {
    runs += arm.methods.size() * (arm.tasks.empty() ? s.tasks : arm.tasks).size();
  }
  return runs * s.seeds.size();
}

// A spec's parameters as `list` shows them: required ones first, they decide whether it runs.
void print_params(const ExperimentSpec& s) {
  for (const auto* p : experiments::required_params(s)) {
    fmt::print("{:<26} needs --param {}=...: {}\n", "", p->name, p->about);
  }
  for (const auto& p : s.params) {
    if (p.fallback)
      fmt::print("{:<26} --param {} (default {}): {}\n", "", p.name, *p.fallback, p.about);
  }
}

nlohmann::json list(const ExperimentFlags& f) {
  nlohmann::json names = nlohmann::json::array(), external = nlohmann::json::array();
  for (const auto& s : experiments::list_experiments(f.specs)) {
    fmt::print("{:<26} {} ({} runs of {} steps)\n{:<26} {}\n", s.name, s.reproduces, runs_of(s),
               s.steps, "", s.description);
    print_params(s);
    names.push_back(s.name);
    if (!experiments::required_params(s).empty()) external.push_back(s.name);
  }
  return {{"experiments", names}, {"need_params", external}};
}

// The spec file's text kept in the experiment directory; a directory made by another version
// of the spec is refused (its arms could be others).
void save_or_check_spec(const fs::path& specs, const std::string& name, const fs::path& out) {
  std::string text = read_file(fs::path(specs) / (name + ".toml"));
  fs::path saved = experiments::experiment_file(out);
  if (fs::exists(saved) && read_file(saved) != text) {
    fail("experiment {}: '{}' was made by another version of its spec; use another --out", name,
         out.string());
  }
  fs::create_directories(out);
  write_file_atomic(saved, text);
}

nlohmann::json run(const ExperimentFlags& f) {
  ExperimentSpec spec = experiments::find_experiment(f.specs, f.name);
  fs::path out = f.out.empty() ? fs::path("runs") / spec.name : fs::path(f.out);
  experiments::ExperimentOverrides overrides{
      {}, f.seeds, f.tasks, f.sets, experiments::parse_param_flags(f.params)};
  if (f.steps > 0) overrides.steps = f.steps;
  auto plans = experiments::experiment_plans(spec, out, overrides);
  const std::string program = fs::read_symlink("/proc/self/exe").string();
  for (auto& p : plans) {
    p.jobs = f.jobs, p.program = program;
    experiments::check_sweep_plan(p);  // every arm before the first run
  }
  if (f.launch.dry_run && f.launch.launcher != "slurm") fail("--dry-run is for --launcher slurm");
  if (!f.launch.dry_run) save_or_check_spec(f.specs, spec.name, out);
  nlohmann::json arms = nlohmann::json::array();
  bool stopped = false;
  for (const auto& p : plans) {
    if (f.launch.launcher == "slurm") {
      arms.push_back(submit_to_slurm(p, f.launch));
      continue;
    }
    stopped = experiments::run_sweep(p);
    arms.push_back(write_results(p, stopped));
    if (stopped) break;
  }
  if (f.launch.launcher == "slurm") {
    if (f.launch.dry_run) return {};
    fmt::print("when the arrays are done: lagea report {} --out {}\n", out.string(),
               (out / "report").string());
  } else if (!stopped) {
    write_report_or_note({out}, out / "report");
  }
  return {
      {"experiment", spec.name}, {"out", out.string()}, {"arms", arms}, {"interrupted", stopped}};
}

}  // namespace

Command experiment_command() {
  return {"experiment",
          "named experiments, one per paper table or figure (experiments/*.toml): list them, or "
          "run one through the sweep engine, then its report",
          [](CLI::App& sub) {
            auto flags = std::make_shared<ExperimentFlags>();
            sub.add_option("--specs", flags->specs, "directory of experiment spec files")
                ->capture_default_str();
            flags->list = sub.add_subcommand("list", "each experiment: what it reproduces, runs");
            flags->run = sub.add_subcommand("run", "train an experiment's runs, then its report");
            add_run_options(*flags->run, *flags);
            // --specs and --json after list or run too
            flags->list->fallthrough();
            flags->run->fallthrough();
            sub.require_subcommand(1);
            return [flags]() -> nlohmann::json {
              return flags->list->parsed() ? list(*flags) : run(*flags);
            };
          }};
}

}  // namespace lagea::cli

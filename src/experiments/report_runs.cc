#include "experiments/report_runs.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "experiments/experiment_spec.h"
#include "experiments/run_config.h"
#include "experiments/run_dir.h"
#include "experiments/sweep_plan_file.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

EvalCurve read_evals(const RunDir& dir) {
  EvalCurve c;
  if (!fs::exists(dir.eval())) return c;
  CsvTable t = read_csv(dir.eval());
  const int step = t.column("step"), success = t.column("success"), any = t.column("success_any"),
            wall = t.column("wall_s");
  for (const auto& row : t.rows) {
    c.step.push_back(row[step]);
    c.success.push_back(row[success]);
    c.success_any.push_back(row[any]);
    c.wall_s.push_back(row[wall]);
  }
  return c;
}

// Each session's host, CPU and build from where.jsonl (lines of older builds lack the latter).
void read_sessions(const RunDir& dir, RunProvenance& p) {
  std::ifstream in(dir.where());
  for (std::string line; std::getline(in, line);) {
    auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object()) continue;
    add_distinct(p.hosts, j.value("host", ""));
    add_distinct(p.cpus, j.value("cpu", ""));
    add_distinct(p.commits, j.value("commit", ""));
  }
}

RunProvenance read_provenance(const RunDir& dir) {
  RunProvenance p;
  read_sessions(dir, p);
  if (!fs::exists(dir.config())) return p;
  RunConfig c;
  configure(c, dir.config().string(), {});
  p.feedback = c.feedback.vlm;
  p.vlm_model = c.feedback.model;
  p.image_encoder = c.image_encoder.spec;
  p.text_encoder = c.text_encoder.spec;
  p.label = c.train.label;
  p.has_config = true;
  return p;
}

ReportRun read_run(const SweepRun& r) {
  RunDir dir{r.dir};
  ReportRun run{read_outcome(r), read_evals(dir), read_provenance(dir)};
  run.provenance.method = r.method;
  return run;
}

// Every arm's runs of the experiment in `dir`, each method labelled by its arm; their variants
// into `variants`, its zero-shot cameras into `b`. Arms not started yet (no sweep.json) are left
// out.
std::vector<ReportRun> experiment_runs(const fs::path& dir, std::set<std::string>& variants,
                                       Benchmark& b) {
  ExperimentSpec spec = parse_experiment(read_file(experiment_file(dir)), dir.filename().string());
  if (!spec.zero_shot.arm.empty()) {
    b.zero_shot_arm = spec.zero_shot.arm;  // one method per arm: its label is its name
    b.zero_shot_cameras = spec.zero_shot.cameras;
  }
  std::vector<ReportRun> runs;
  for (const auto& arm : spec.arms) {
    auto plan = load_plan(arm.name.empty() ? dir : dir / arm.name);
    if (!plan) continue;
    variants.insert(plan->variant);
    for (auto& run : load_sweep(*plan).runs) {
      run.outcome.run.method = arm_label(arm, run.outcome.run.method);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

// The seeds the runs have between them and the largest budget.
void describe(Benchmark& b) {
  std::set<int64_t> seeds;
  for (const auto& r : b.runs) {
    seeds.insert(r.outcome.run.seed);
    b.steps = std::max(b.steps, r.outcome.steps);
  }
  b.seeds.assign(seeds.begin(), seeds.end());
  if (b.variant.empty()) b.variant = "fixed";
}

// A run directory's (task, method, seed) and variant, from its summary.json, or from its
// config.toml while its first session trains (train writes summary.json as a session ends).
std::pair<SweepRun, std::string> identity_of(const fs::path& dir) {
  RunDir run{dir};
  if (!fs::exists(run.summary())) {
    RunConfig c;
    configure(c, run.config().string(), {});
    return {{c.env.task, c.train.method, c.env.seed, dir}, c.env.variant};
  }
  auto s = nlohmann::json::parse(read_file(run.summary()));
  return {{s.value("task", ""), s.value("method", ""), s.value("seed", int64_t{0}), dir},
          s.value("variant", "fixed")};
}

bool is_run_dir(const fs::path& dir) {
  return fs::exists(RunDir{dir}.summary()) || fs::exists(RunDir{dir}.config());
}

std::vector<fs::path> run_dirs_in(const fs::path& dir) {
  if (is_run_dir(dir)) return {dir};
  std::vector<fs::path> found;
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (is_run_dir(e.path())) found.push_back(e.path());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

void add_distinct(std::vector<std::string>& values, const std::string& v) {
  if (!v.empty() && std::find(values.begin(), values.end(), v) == values.end()) {
    values.push_back(v);
  }
}

Benchmark load_sweep(const SweepPlan& plan) {
  Benchmark b{plan.methods, plan.tasks, {}, plan.variant, plan.steps, {}};
  for (const auto& r : sweep_runs(plan)) {
    b.runs.push_back(read_run(r));
    b.runs.back().provenance.sets = plan.sets;
  }
  describe(b);
  b.steps = plan.steps;  // the plan's budget, also while runs are unfinished
  return b;
}

Benchmark load_benchmark(const std::vector<fs::path>& dirs) {
  Benchmark b;
  std::set<std::string> variants;
  auto add = [&](const ReportRun& run) {
    add_distinct(b.tasks, run.outcome.run.task);
    add_distinct(b.methods, run.outcome.run.method);
    b.runs.push_back(run);
  };
  for (const auto& dir : dirs) {
    if (fs::is_regular_file(dir) && dir.extension() == ".csv") {
      for (const auto& o : parse_sweep_csv(read_file(dir), dir.string())) {
        ReportRun run{o, {}, {}};
        run.provenance.method = o.run.method;
        add(run);
      }
      continue;
    }
    if (fs::exists(experiment_file(dir))) {
      for (const auto& run : experiment_runs(dir, variants, b)) add(run);
      continue;
    }
    if (auto plan = load_plan(dir)) {
      Benchmark sweep = load_sweep(*plan);
      variants.insert(sweep.variant);
      for (const auto& run : sweep.runs) add(run);
      continue;
    }
    std::vector<fs::path> runs = run_dirs_in(dir);
    if (runs.empty())
      fail("report: '{}' holds no run (no summary.json, config.toml or sweep.json)", dir.string());
    for (const auto& run_dir : runs) {
      auto [identity, variant] = identity_of(run_dir);
      variants.insert(variant);
      ReportRun run = read_run(identity);  // its provenance names the method it trained
      if (!run.provenance.label.empty()) run.outcome.run.method = run.provenance.label;
      add(run);
    }
  }
  if (b.runs.empty()) {
    fail("report: '{}' holds no run yet (an experiment none of whose arms started)",
         dirs.front().string());
  }
  b.variant = fmt::format("{}", fmt::join(variants, " and "));
  describe(b);
  return b;
}

}  // namespace lagea::experiments

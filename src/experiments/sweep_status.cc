#include "experiments/sweep_status.h"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>

#include "core/files.h"
#include "experiments/run_dir.h"
#include "experiments/slurm.h"
#include "experiments/subprocess.h"

namespace lagea::experiments {

namespace fs = std::filesystem;

namespace {

fs::path run_log(const SweepRun& run) { return run.dir.string() + ".log"; }

std::string last_line(const fs::path& file) {
  std::ifstream in(file);
  std::string last;
  for (std::string line; std::getline(in, line);) {
    if (!first_line(line).empty()) last = line;
  }
  return last;
}

bool stopped_with_checkpoint(const SweepRun& run) {
  RunDir dir{run.dir};
  if (!fs::exists(dir.summary()) || !fs::exists(dir.latest_checkpoint())) return false;
  return read_file(dir.summary()).find("\"interrupted\": true") != std::string::npos;
}

// What a Slurm tool says, or why it could not ("sacct: ..." without accounting storage).
void print_tool(std::FILE* out, const std::vector<std::string>& args) {
  if (!on_path(args[0])) {
    fmt::print(out, "  {}: not on PATH\n", args[0]);
    return;
  }
  CommandResult r = run_command(args);
  if (r.status != 0) {
    fmt::print(out, "  {}: unavailable ({})\n", args[0], first_line(r.err));
  } else if (first_line(r.out).empty()) {
    fmt::print(out, "  {}: nothing\n", args[0]);
  } else {
    fmt::print(out, "  {}:\n", args[0]);
    std::stringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) fmt::print(out, "    {}\n", line);
  }
}

void print_slurm_job(const fs::path& sweep, std::FILE* out) {
  std::string job = last_slurm_job(sweep);
  if (job.empty()) return;
  fmt::print(out, "slurm job array {}:\n", job);
  print_tool(out, {"squeue", "-h", "-j", job, "-o", "%i %T %R"});
  print_tool(out, {"sacct", "-n", "-X", "-P", "-j", job, "-o", "JobID,State,ExitCode"});
}

}  // namespace

const char* state_name(RunState state) {
  static constexpr const char* kNames[] = {"done", "running", "stopped", "failed", "pending"};
  return kNames[static_cast<int>(state)];
}

RunState run_state(const SweepRun& run) {
  if (run_finished(run)) return RunState::kDone;
  if (run_dir_in_use(RunDir{run.dir})) return RunState::kRunning;
  if (stopped_with_checkpoint(run)) return RunState::kStopped;
  if (fs::exists(run_log(run))) return RunState::kFailed;
  return RunState::kPending;
}

nlohmann::json print_sweep_status(const SweepPlan& plan, std::FILE* out) {
  std::map<std::string, int> counts = {
      {"done", 0}, {"running", 0}, {"stopped", 0}, {"failed", 0}, {"pending", 0}};
  const auto runs = sweep_runs(plan);
  for (size_t i = 0; i < runs.size(); ++i) {
    RunState state = run_state(runs[i]);
    ++counts[state_name(state)];
    std::string why = state == RunState::kFailed ? "  " + last_line(run_log(runs[i])) : "";
    fmt::print(out, "  {:3} {:8} {} {} seed {}{}\n", i, state_name(state), runs[i].task,
               runs[i].method, runs[i].seed, why);
  }
  fmt::print(out, "sweep {}: {} runs: {} done, {} running, {} stopped, {} failed, {} pending\n",
             plan.out.string(), runs.size(), counts["done"], counts["running"], counts["stopped"],
             counts["failed"], counts["pending"]);
  print_slurm_job(plan.out, out);
  nlohmann::json j = counts;
  j["out"] = plan.out.string();
  j["runs"] = runs.size();
  return j;
}

}  // namespace lagea::experiments

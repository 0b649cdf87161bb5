#include "experiments/sweep.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "experiments/run_config.h"
#include "experiments/run_dir.h"
#include "experiments/stop_signals.h"
#include "experiments/subprocess.h"
#include "experiments/sweep_plan_file.h"
#include "shaping/methods.h"
#include "tasks/registry.h"

extern char** environ;

namespace lagea::experiments {

namespace fs = std::filesystem;

void check_sweep_plan(const SweepPlan& p) {
  if (p.methods.empty() || p.tasks.empty() || p.seeds.empty()) {
    fail("a sweep needs at least one method, task and seed");
  }
  if (p.steps < 1) fail("sweep --steps {} must be at least 1", p.steps);
  if (p.jobs < 1) fail("sweep --jobs {} must be at least 1", p.jobs);
  if (p.program.empty()) fail("sweep: no lagea program to run");
  if (p.variant != "fixed" && p.variant != "random") {
    fail("variant '{}' is invalid (expected fixed or random)", p.variant);
  }
  for (const auto& m : p.methods) shaping::find_method(m);    // throws for an unknown method
  for (const auto& t : p.tasks) tasks::resolve_task_name(t);  // throws for an unknown task
  for (int64_t s : p.seeds) {
    if (s < 0) fail("sweep seed {} must be >= 0", s);
  }
  RunConfig config;
  configure(config, "", p.sets);  // a bad --set fails here, not in every run
}

namespace {

// summary.json of a run, or null when there is none yet.
nlohmann::json read_summary(const fs::path& dir) {
  RunDir run{dir};
  if (!fs::exists(run.summary())) return nullptr;
  return nlohmann::json::parse(read_file(run.summary()));
}

}  // namespace

bool run_finished(const SweepRun& r) {
  auto s = read_summary(r.dir);
  return !s.is_null() && !s.value("interrupted", true);
}

std::vector<std::string> train_args(const SweepPlan& p, const SweepRun& r) {
  std::vector<std::string> args = {p.program, "train"};
  if (fs::exists(RunDir{r.dir}.latest_checkpoint())) {
    args.insert(args.end(), {"--resume", r.dir.string()});
  } else {
    // a run that died before its first checkpoint starts over
    fs::remove_all(r.dir);
    args.insert(args.end(), {"--task", r.task, "--variant", p.variant, "--method", r.method,
                             "--seed", std::to_string(r.seed), "--run-dir", r.dir.string()});
    for (const auto& s : p.sets) args.insert(args.end(), {"--set", s});
  }
  // the steps and the thread count are the sweep's, also when resuming
  args.insert(args.end(), {"--steps", std::to_string(p.steps), "--threads", "1"});
  return args;
}

namespace {

// Starts `lagea train ...` with stdout and stderr appended to <dir>.log.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  std::vector<char*> argv = exec_argv(args);
  pid_t pid = 0;
  int rc = posix_spawn(&pid, args[0].c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) fail("cannot start '{}': {}", args[0], std::strerror(rc));
  return pid;
}

std::string exit_text(int status) {
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {}", WTERMSIG(status));
  return fmt::format("exit status {}", WEXITSTATUS(status));
}

std::string label(const SweepRun& r) {
  return fmt::format("{} {} seed {}", r.task, r.method, r.seed);
}

}  // namespace

std::vector<SweepRun> sweep_runs(const SweepPlan& plan) {
  std::vector<SweepRun> runs;
  for (const auto& task : plan.tasks) {
    for (const auto& method : plan.methods) {
      for (int64_t seed : plan.seeds) {
        runs.push_back(
            {task, method, seed, plan.out / fmt::format("{}__{}__{}", task, method, seed)});
      }
    }
  }
  return runs;
}

bool run_sweep(const SweepPlan& plan, std::FILE* log) {
  check_sweep_plan(plan);
  save_or_check_plan(plan);
  const std::vector<SweepRun> runs = sweep_runs(plan);
  std::vector<SweepRun> todo;
  for (const auto& r : runs) {
    if (!run_finished(r)) todo.push_back(r);
  }
  const size_t total = runs.size(), done_before = total - todo.size();
  fmt::print(log, "sweep {}: {} runs, {} finished before, {} to train, {} at a time\n",
             plan.out.string(), total, done_before, todo.size(), plan.jobs);
  std::fflush(log);
  StopSignals stop;
  bool forwarded = false;
  using Clock = std::chrono::steady_clock;
  const auto sweep_start = Clock::now();
  std::map<pid_t, std::pair<SweepRun, Clock::time_point>> running;
  size_t next = 0, done = done_before;
  while ((next < todo.size() && !stop.requested()) || !running.empty()) {
    while (!stop.requested() && next < todo.size() && running.size() < size_t(plan.jobs)) {
      const SweepRun& r = todo[next++];
      fs::path child_log = r.dir.string() + ".log";
      running[spawn(train_args(plan, r), child_log)] = {r, Clock::now()};
      fmt::print(log, "  start   {} (log {})\n", label(r), child_log.string());
      std::fflush(log);
    }
    int status = 0;
    pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno != EINTR) break;
      // a stop signal: ask every child to checkpoint and stop (a terminal's ^C reaches them
      // anyway; a kill of the sweep alone does not)
      if (stop.requested() && !forwarded) {
        for (const auto& [child, run] : running) ::kill(child, SIGINT);
        forwarded = true;
      }
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    auto [run, start] = it->second;
    running.erase(it);
    double minutes = std::chrono::duration<double>(Clock::now() - start).count() / 60;
    auto summary = read_summary(run.dir);
    bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && run_finished(run);
    if (ok) ++done;
    std::string what = fmt::format("{} [{}/{}] {:.1f} min", label(run), done, total, minutes);
    if (ok) {
      fmt::print(log, "  done    {}, eval success {:.2f}\n", what,
                 summary.value("eval_success", 0.0));
    } else if (!summary.is_null() && summary.value("interrupted", false)) {
      fmt::print(log, "  stopped {} (checkpointed)\n", what);
    } else {
      fmt::print(log, "  FAILED  {} ({}; see {}.log)\n", what, exit_text(status), run.dir.string());
    }
    std::fflush(log);
  }
  fmt::print(log, "sweep session: {} of {} runs finished, {:.1f} min of wall-clock\n", done, total,
             std::chrono::duration<double>(Clock::now() - sweep_start).count() / 60);
  if (stop.requested()) fmt::print(log, "sweep stopped: rerun the same command to continue\n");
  return stop.requested();
}

SweepOutcome read_outcome(const SweepRun& r) {
  SweepOutcome o{r};
  o.finished = run_finished(r);
  if (!o.finished) return o;
  auto s = read_summary(r.dir);
  o.success = s.value("eval_success", 0.0);
  o.success_any = s.value("eval_success_any", 0.0);
  o.best_success = s.value("best_eval_success", 0.0);
  o.wall_s = s.value("wall_s", 0.0);
  o.steps = s.value("steps", int64_t{0});
  o.first_solved_step = s.value("first_solved_step", int64_t{-1});
  return o;
}

std::vector<SweepOutcome> collect_sweep(const SweepPlan& plan) {
  std::vector<SweepOutcome> out;
  for (auto& r : sweep_runs(plan)) out.push_back(read_outcome(r));
  return out;
}

constexpr const char* kSweepCsvHeader =
    "task,method,seed,finished,steps,eval_success,eval_success_any,best_eval_success,"
    "first_solved_step,wall_s";

std::string sweep_csv(const std::vector<SweepOutcome>& outcomes) {
  std::string csv = std::string(kSweepCsvHeader) + "\n";
  for (const auto& o : outcomes) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{:.1f}\n", o.run.task, o.run.method, o.run.seed,
                       int(o.finished), o.steps, o.success, o.success_any, o.best_success,
                       o.first_solved_step, o.wall_s);
  }
  return csv;
}

std::vector<SweepOutcome> parse_sweep_csv(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line) || line != kSweepCsvHeader) {
    fail("{}: not a results.csv (expected the header '{}')", name, kSweepCsvHeader);
  }
  std::vector<SweepOutcome> out;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
    SweepOutcome o;
    try {
      if (f.size() != 10) throw std::invalid_argument("field count");
      o.run = {f[0], f[1], std::stoll(f[2]), {}};
      o.finished = f[3] == "1";
      o.steps = std::stoll(f[4]), o.first_solved_step = std::stoll(f[8]);
      o.success = std::stod(f[5]), o.success_any = std::stod(f[6]);
      o.best_success = std::stod(f[7]), o.wall_s = std::stod(f[9]);
    } catch (const std::exception&) {
      fail("{} line {}: '{}' is not a results.csv row", name, number, line);
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace lagea::experiments

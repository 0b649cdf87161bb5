#include "experiments/slurm.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "experiments/run_dir.h"
#include "experiments/subprocess.h"
#include "experiments/sweep_plan_file.h"

namespace lagea::experiments {

namespace fs = std::filesystem;

namespace {

// 'text' for bash, so paths with spaces or quotes stay one word.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string sbatch_line(const std::string& option) {
  return option.rfind("#SBATCH", 0) == 0 ? option + "\n" : "#SBATCH " + option + "\n";
}

std::string sbatch_header(const SweepPlan& plan, const SlurmOptions& o,
                          const std::vector<size_t>& indices) {
  std::string h = sbatch_line("--job-name=lagea-sweep");
  h += sbatch_line("--array=" + array_spec(indices));
  h += sbatch_line(fmt::format("--cpus-per-task={}", o.cpus_per_task));
  if (!o.time.empty()) h += sbatch_line("--time=" + o.time);
  if (!o.mem.empty()) h += sbatch_line("--mem=" + o.mem);
  if (!o.partition.empty()) h += sbatch_line("--partition=" + o.partition);
  if (!o.account.empty()) h += sbatch_line("--account=" + o.account);
  h += sbatch_line("--output=" + (plan.out / "slurm" / "%A_%a.out").string());
  h += sbatch_line(fmt::format("--signal=B:USR1@{}", o.warn_s));
  h += sbatch_line("--requeue");
  h += sbatch_line("--open-mode=append");  // a requeued task's output follows the first one's
  for (const auto& line : o.sbatch_lines) h += sbatch_line(line);
  return h;
}

// The batch shell's body. Slurm's B:USR1 reaches only this shell, so it runs lagea in the
// background and waits (a foreground child would delay the trap until it ends) and passes the
// signal on. `scontrol requeue` kills this shell at once, so it comes last, after lagea
// checkpointed and exited.
std::string batch_body(const SweepPlan& plan) {
  return fmt::format(
      R"(set -u
echo "lagea sweep: array task $SLURM_ARRAY_TASK_ID (job $SLURM_JOB_ID) on $(hostname), restart ${{SLURM_RESTART_COUNT:-0}}"
{} sweep --array-task {} &
child=$!
stopped=0
trap 'stopped=1; kill -USR1 "$child" 2>/dev/null' USR1 TERM
# a trapped signal ends a wait early: wait again while the child lives, then for its status
wait "$child"
while kill -0 "$child" 2>/dev/null; do wait "$child"; done
wait "$child"
rc=$?
# 3: checkpointed on the signal; above 128: the signal came before lagea could take it
if [ "$rc" -eq 3 ] || {{ [ "$stopped" = 1 ] && [ "$rc" -gt 128 ]; }}; then
  echo "lagea sweep: stopped (exit status $rc): requeueing $SLURM_JOB_ID to resume"
  scontrol requeue "$SLURM_JOB_ID"
fi
exit "$rc"
)",
      shell_quoted(plan.program), shell_quoted(plan.out.string()));
}

// Refuses a second submission while tasks of the last one are queued: both would train a run.
void check_no_job_queued(const fs::path& out) {
  std::string job = last_slurm_job(out);
  if (job.empty()) return;
  CommandResult q = run_command({"squeue", "-h", "-j", job, "-o", "%i"});
  if (q.status == 0 && !first_line(q.out).empty()) {
    fail("sweep '{}': its Slurm job {} is still queued or running (see lagea sweep --status {})",
         out.string(), job, out.string());
  }
}

// The line of sbatch's stderr that says what went wrong.
std::string sbatch_error(const CommandResult& r) {
  std::stringstream lines(r.err);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("error:") != std::string::npos) return first_line(line);
  }
  std::string line = first_line(r.err);
  return line.empty() ? fmt::format("exit status {}", r.status) : line;
}

size_t array_index() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  if (!id) {
    fail("--array-task runs inside a sweep's Slurm job array: SLURM_ARRAY_TASK_ID is not set");
  }
  char* end = nullptr;
  long index = std::strtol(id, &end, 10);
  if (*id == '\0' || *end != '\0' || index < 0)
    fail("SLURM_ARRAY_TASK_ID '{}' is not an index", id);
  return static_cast<size_t>(index);
}

// Replaces this process by `args`, stdout and stderr appended to `log`.
[[noreturn]] void exec_logged(const std::vector<std::string>& args, const fs::path& log) {
  int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) fail("cannot write '{}': {}", log.string(), std::strerror(errno));
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  ::close(fd);
  ::execv(args[0].c_str(), exec_argv(args).data());
  fail("cannot start '{}': {}", args[0], std::strerror(errno));
}

}  // namespace

std::string array_spec(const std::vector<size_t>& indices) {
  std::string spec;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!spec.empty()) spec += ",";
    spec += j == i ? fmt::format("{}", indices[i]) : fmt::format("{}-{}", indices[i], indices[j]);
    i = j + 1;
  }
  return spec;
}

std::string slurm_script(const SweepPlan& plan, const SlurmOptions& options,
                         const std::vector<size_t>& indices) {
  return fmt::format(
      "#!/bin/bash\n# lagea sweep {}: array task i trains run i of its sweep.json ({} of {} runs "
      "here)\n{}\n{}",
      plan.out.string(), indices.size(), sweep_runs(plan).size(),
      sbatch_header(plan, options, indices), batch_body(plan));
}

std::vector<size_t> unfinished_runs(const SweepPlan& plan) {
  std::vector<size_t> todo;
  auto runs = sweep_runs(plan);
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!run_finished(runs[i])) todo.push_back(i);
  }
  return todo;
}

fs::path slurm_jobs_file(const fs::path& out) { return out / "slurm_jobs"; }

std::string last_slurm_job(const fs::path& out) {
  std::ifstream in(slurm_jobs_file(out));
  std::string job;
  for (std::string line; std::getline(in, line);) {
    if (!first_line(line).empty()) job = first_line(line);
  }
  return job;
}

std::string submit_sweep(const SweepPlan& plan, const SlurmOptions& options) {
  check_sweep_plan(plan);
  check_saved_plan(plan);
  if (!on_path("sbatch")) {
    fail("--launcher slurm: there is no 'sbatch' on PATH (run it where Slurm's commands are)");
  }
  check_no_job_queued(plan.out);
  auto todo = unfinished_runs(plan);
  if (todo.empty()) return "";
  save_or_check_plan(plan);
  fs::create_directories(plan.out / "slurm");  // Slurm does not create the output's directory
  fs::path script = plan.out / "sweep.sbatch";
  write_file_atomic(script, slurm_script(plan, options, todo));
  CommandResult r = run_command({"sbatch", "--parsable", script.string()});
  if (r.status != 0) fail("sbatch did not take the sweep's job array: {}", sbatch_error(r));
  std::string job = first_line(r.out);
  job = job.substr(0, job.find(';'));  // "<id>;<cluster>" on a multi-cluster setup
  if (job.empty()) fail("sbatch printed no job id (stdout '{}')", r.out);
  std::ofstream(slurm_jobs_file(plan.out), std::ios::app) << job << "\n";
  return job;
}

void run_array_task(const fs::path& out, const std::string& program) {
  auto plan = load_plan(out);
  if (!plan) fail("--array-task: '{}' holds no sweep plan (sweep.json)", out.string());
  plan->program = program;
  const size_t index = array_index();
  const auto runs = sweep_runs(*plan);
  if (index >= runs.size()) {
    fail("SLURM_ARRAY_TASK_ID {} is past the sweep's {} runs", index, runs.size());
  }
  const SweepRun& run = runs[index];
  if (run_finished(run)) {
    fmt::print("run {} is finished already\n", run.dir.string());
    return;
  }
  fs::path log = run.dir.string() + ".log";
  fmt::print("run {}: {} {} seed {} (log {})\n", index, run.task, run.method, run.seed,
             log.string());
  std::fflush(stdout);
  exec_logged(train_args(*plan, run), log);
}

}  // namespace lagea::experiments

#include "experiments/slurm.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

#include "core/files.h"
#include "experiments/run_dir.h"
#include "experiments/stop_signals.h"
#include "experiments/subprocess.h"
#include "experiments/sweep_plan_file.h"
#include "experiments/sweep_status.h"
#include "experiments/where_ran.h"
#include "sweep_fixtures.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// PATH is `dir` alone for the life of the object, so the stand-ins in it are what runs.
class PathOnly {
 public:
  explicit PathOnly(const fs::path& dir) : old_(std::getenv("PATH")) {
    ::setenv("PATH", dir.c_str(), 1);
  }
  ~PathOnly() { ::setenv("PATH", old_.c_str(), 1); }

 private:
  std::string old_;
};

TEST(Slurm, ArraySpecCompressesRanges) {
  EXPECT_EQ(array_spec({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(array_spec({0, 2, 3, 7}), "0,2-3,7");
  EXPECT_EQ(array_spec({5}), "5");
}

TEST(Slurm, ScriptAsksForTheOptionsTheWarningSignalAndRequeue) {
  SweepPlan p = plan_in(fresh_dir("lagea_slurm_script"));
  SlurmOptions o;
  o.time = "02:00:00", o.mem = "4G", o.partition = "gpu", o.account = "rl";
  o.sbatch_lines = {"--qos=long", "#SBATCH --exclusive"};
  o.warn_s = 120;
  std::string s = slurm_script(p, o, {0, 1, 2, 3, 4, 5, 6, 7});
  for (const char* line :
       {"#SBATCH --array=0-7\n", "#SBATCH --cpus-per-task=1\n", "#SBATCH --time=02:00:00\n",
        "#SBATCH --mem=4G\n", "#SBATCH --partition=gpu\n", "#SBATCH --account=rl\n",
        "#SBATCH --qos=long\n", "#SBATCH --exclusive\n", "#SBATCH --signal=B:USR1@120\n",
        "#SBATCH --requeue\n", "#SBATCH --open-mode=append\n"}) {
    EXPECT_TRUE(has(s, line)) << line << "\n" << s;
  }
  EXPECT_TRUE(has(s, "'/bin/false' sweep --array-task '" + p.out.string() + "' &")) << s;
  EXPECT_TRUE(s.rfind("#!/bin/bash\n", 0) == 0);
  // no #SBATCH line after the first command: sbatch stops reading options there
  EXPECT_LT(s.rfind("#SBATCH"), s.find("set -u"));
  EXPECT_FALSE(has(slurm_script(p, SlurmOptions{}, {0}), "--time="));
}

TEST(Slurm, OnlyUnfinishedRunsGetAnArrayTask) {
  SweepPlan p = plan_in(fresh_dir("lagea_slurm_unfinished"));
  auto runs = sweep_runs(p);
  write_summary(runs[1].dir, 1);
  write_summary(runs[4].dir, 1, /*interrupted=*/true);  // stopped: it still has to finish
  EXPECT_EQ(array_spec(unfinished_runs(p)), "0,2-7");
}

// The batch shell as Slurm runs it, with stand-ins for lagea and scontrol: USR1 to the shell
// reaches lagea, which exits 3, and the shell requeues its job.
TEST(Slurm, BatchShellPassesTheSignalOnAndRequeuesOnExitThree) {
  fs::path dir = fresh_dir("lagea_slurm_batch");
  SweepPlan p = plan_in(dir / "sweep");
  p.program =
      write_script(dir / "lagea", "sleep 30 & s=$!\ntrap 'echo checkpointed > " +
                                      (dir / "ckpt").string() + "; kill $s; exit 3' USR1\nwait\n")
          .string();
  write_script(dir / "scontrol", "echo \"$@\" > " + (dir / "scontrol.txt").string() + "\n");
  fs::path script = dir / "job.sh";
  std::ofstream(script) << slurm_script(p, SlurmOptions{}, {0});
  std::string path = "PATH=" + dir.string() + ":/usr/bin:/bin";
  char* env[] = {path.data(), const_cast<char*>("SLURM_JOB_ID=42"),
                 const_cast<char*>("SLURM_ARRAY_TASK_ID=0"), nullptr};
  pid_t shell = ::fork();
  if (shell == 0) {
    ::execle("/bin/bash", "bash", script.c_str(), nullptr, env);
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(shell, SIGUSR1);
  int status = 0;
  ::waitpid(shell, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_EQ(read_file(dir / "ckpt"), "checkpointed\n");
  EXPECT_EQ(read_file(dir / "scontrol.txt"), "requeue 42\n");
}

TEST(Slurm, PlanIsSavedAndAnotherOneRefusedNamingTheField) {
  SweepPlan p = plan_in(fresh_dir("lagea_slurm_plan"));
  p.sets = {"train.warmup=7"};
  save_or_check_plan(p);
  auto loaded = load_plan(p.out);
  ASSERT_TRUE(loaded);
  EXPECT_EQ(plan_json(*loaded), plan_json(p));
  EXPECT_EQ(loaded->out, p.out);
  save_or_check_plan(p);  // the same plan again is fine
  std::string saved = read_file(plan_file(p.out));
  SweepPlan other = p;
  other.steps = 200;
  EXPECT_TRUE(has(error_of([&] { save_or_check_plan(other); }), "--steps are 100, not 200"));
  other = p;
  other.sets.clear();
  EXPECT_TRUE(has(error_of([&] { check_saved_plan(other); }),
                  "its --set overrides are train.warmup=7, not (none)"));
  EXPECT_EQ(read_file(plan_file(p.out)), saved);  // nothing changed
  EXPECT_FALSE(load_plan(fresh_dir("lagea_slurm_no_plan")));
}

TEST(Slurm, SubmitRefusesWithoutSbatchOnPath) {
  fs::path dir = fresh_dir("lagea_slurm_no_sbatch");
  SweepPlan p = plan_in(dir / "sweep");
  PathOnly path(dir);
  EXPECT_TRUE(has(error_of([&] { submit_sweep(p, SlurmOptions{}); }), "no 'sbatch' on PATH"));
  EXPECT_FALSE(fs::exists(p.out));  // nothing written
}

TEST(Slurm, SubmitShowsSbatchsErrorLine) {
  fs::path dir = fresh_dir("lagea_slurm_sbatch_fails");
  write_script(dir / "sbatch",
               "echo 'sbatch: error: invalid partition specified: nope' >&2\n"
               "echo 'sbatch: error: Batch job submission failed: Invalid partition name' >&2\n"
               "exit 1\n");
  SweepPlan p = plan_in(dir / "sweep");
  PathOnly path(dir);
  EXPECT_EQ(error_of([&] { submit_sweep(p, SlurmOptions{}); }),
            "sbatch did not take the sweep's job array: sbatch: error: invalid partition "
            "specified: nope");
  EXPECT_FALSE(fs::exists(slurm_jobs_file(p.out)));
}

TEST(Slurm, SubmitRecordsTheJobAndRefusesASecondWhileItIsQueued) {
  fs::path dir = fresh_dir("lagea_slurm_submit");
  write_script(dir / "sbatch",
               "echo \"$@\" > " + (dir / "sbatch.txt").string() + "\necho '77;cluster'\n");
  write_script(dir / "squeue", "echo 77_3\n");
  SweepPlan p = plan_in(dir / "sweep");
  PathOnly path(dir);
  EXPECT_EQ(submit_sweep(p, SlurmOptions{}), "77");
  EXPECT_EQ(read_file(dir / "sbatch.txt"),
            "--parsable " + (p.out / "sweep.sbatch").string() + "\n");
  EXPECT_TRUE(fs::is_directory(p.out / "slurm"));
  EXPECT_EQ(last_slurm_job(p.out), "77");
  EXPECT_TRUE(has(error_of([&] { submit_sweep(p, SlurmOptions{}); }), "job 77 is still queued"));
}

TEST(Slurm, ArrayTaskRefusesAMissingOrOutOfRangeIndex) {
  SweepPlan p = plan_in(fresh_dir("lagea_slurm_array_task"));
  save_or_check_plan(p);
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_TRUE(has(error_of([&] { run_array_task(p.out, "/bin/false"); }),
                  "SLURM_ARRAY_TASK_ID is not set"));
  ::setenv("SLURM_ARRAY_TASK_ID", "8", 1);
  EXPECT_TRUE(has(error_of([&] { run_array_task(p.out, "/bin/false"); }), "past the sweep's 8"));
  ::setenv("SLURM_ARRAY_TASK_ID", "3", 1);
  write_summary(sweep_runs(p)[3].dir, 1);
  EXPECT_EQ(error_of([&] { run_array_task(p.out, "/bin/false"); }), "");  // finished: returns
  ::unsetenv("SLURM_ARRAY_TASK_ID");
}

TEST(Slurm, StatusReadsEachRunsStateFromItsDirectory) {
  SweepPlan p = plan_in(fresh_dir("lagea_slurm_status"));
  auto runs = sweep_runs(p);
  write_summary(runs[0].dir, 1);
  write_summary(runs[1].dir, 0, /*interrupted=*/true);
  fs::create_directories(RunDir{runs[1].dir}.checkpoints());
  std::ofstream(RunDir{runs[1].dir}.latest_checkpoint()) << "x";
  std::ofstream(runs[2].dir.string() + ".log") << "lagea: error: out of memory\n";
  fs::create_directories(runs[3].dir);
  RunDirLock training(RunDir{runs[3].dir});
  EXPECT_EQ(run_state(runs[0]), RunState::kDone);
  EXPECT_EQ(run_state(runs[1]), RunState::kStopped);
  EXPECT_EQ(run_state(runs[2]), RunState::kFailed);
  EXPECT_EQ(run_state(runs[3]), RunState::kRunning);
  EXPECT_EQ(run_state(runs[4]), RunState::kPending);
  auto counts = print_sweep_status(p, stderr);
  EXPECT_EQ(counts["done"], 1);
  EXPECT_EQ(counts["pending"], 4);
}

TEST(Slurm, WhereRanNamesTheHostCpuBuildAndTheSlurmIds) {
  ::setenv("SLURM_ARRAY_JOB_ID", "12", 1);
  ::setenv("SLURM_RESTART_COUNT", "1", 1);
  auto j = nlohmann::json::parse(where_ran_line(300));
  ::unsetenv("SLURM_ARRAY_JOB_ID");
  ::unsetenv("SLURM_RESTART_COUNT");
  EXPECT_EQ(j["SLURM_ARRAY_JOB_ID"], "12");
  EXPECT_EQ(j["SLURM_RESTART_COUNT"], "1");
  EXPECT_EQ(j["from_step"], 300);
  EXPECT_FALSE(j["host"].get<std::string>().empty());
  EXPECT_NE(j["cpu"].get<std::string>().find(" cores"), std::string::npos) << j;
  EXPECT_EQ(j["commit"], "unknown");  // only the lagea binary links the generated commit
  EXPECT_FALSE(j.contains("SLURM_JOB_ID") && std::getenv("SLURM_JOB_ID") == nullptr);
}

TEST(Slurm, Usr1IsAStopRequest) {
  StopSignals stop;
  ::raise(SIGUSR1);
  EXPECT_TRUE(StopSignals::requested());
}

TEST(Slurm, RunCommandReadsBothStreamsAndTheStatus) {
  CommandResult r = run_command({"sh", "-c", "echo out; echo err >&2; exit 4"});
  EXPECT_EQ(r.status, 4);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
  EXPECT_EQ(run_command({"lagea-no-such-tool"}).status, 127);
  EXPECT_EQ(first_line("\n  sbatch: error: x \nmore"), "sbatch: error: x");
}

}  // namespace
}  // namespace lagea::experiments

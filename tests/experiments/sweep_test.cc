#include "experiments/sweep.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/stat.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include "core/error.h"
#include "core/files.h"
#include "experiments/report.h"
#include "experiments/run_dir.h"
#include "sweep_fixtures.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

TEST(Sweep, TableIsMeanAndPopulationStdOverSeeds) {
  SweepPlan p = plan_in(fresh_dir("lagea_sweep_table"));
  auto runs = sweep_runs(p);
  ASSERT_EQ(runs.size(), 8u);
  // reach: sac 1, 0; lagea 1, 1.  door-open: sac 0, 0; lagea 1 and one interrupted run
  std::map<std::string, double> success = {{"reach__sac__1", 1},      {"reach__sac__2", 0},
                                           {"reach__lagea__1", 1},    {"reach__lagea__2", 1},
                                           {"door-open__sac__1", 0},  {"door-open__sac__2", 0},
                                           {"door-open__lagea__1", 1}};
  for (const auto& r : runs) {
    auto name = r.dir.filename().string();
    if (success.count(name)) write_summary(r.dir, success[name]);
  }
  write_summary(p.out / "door-open__lagea__2", 1, /*interrupted=*/true);
  auto outcomes = collect_sweep(p);
  std::string md = results_markdown(load_sweep(p));  // final-step table first, then any-step
  EXPECT_NE(md.find("| Task | sac | lagea |"), std::string::npos) << md;
  EXPECT_NE(md.find("| reach | 50.0 (50.0) | 100.0 (0.0) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| door-open | 0.0 (0.0) | 100.0 (0.0) |"), std::string::npos) << md;
  // Average: sac per seed (1+0)/2 = 0.5 and (0+0)/2 = 0 -> 25 (25); lagea has one complete seed
  EXPECT_NE(md.find("| Average | 25.0 (25.0) | 100.0 (0.0) |"), std::string::npos) << md;
  EXPECT_NE(md.find("7 of 8 runs finished"), std::string::npos) << md;
  std::string csv = sweep_csv(outcomes);
  EXPECT_NE(csv.find("door-open,lagea,2,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("reach,sac,1,1,100,1,"), std::string::npos) << csv;
}

// A stand-in for `lagea train`: writes a finished summary.json into its --run-dir and records
// its arguments, so the process handling is tested without training.
fs::path fake_trainer(const fs::path& dir) {
  fs::path script = dir / "fake_train.sh";
  std::ofstream(script) << "#!/bin/sh\n"
                           "echo \"$@\" >> "
                        << (dir / "calls.txt").string()
                        << "\n"
                           "while [ $# -gt 0 ]; do\n"
                           "  case $1 in --run-dir|--resume) d=$2;; esac; shift\n"
                           "done\n"
                           "mkdir -p $d && echo '{\"eval_success\": 1, \"interrupted\": false}'"
                           " > $d/summary.json\n";
  ::chmod(script.c_str(), 0755);
  return script;
}

int lines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(Sweep, TrainsEachRunOnceAndSkipsFinishedOnesWhenRerun) {
  fs::path out = fresh_dir("lagea_sweep_run");
  SweepPlan p = plan_in(out);
  p.program = fake_trainer(out).string();
  p.sets = {"train.warmup=7"};
  run_sweep(p, stderr);
  EXPECT_EQ(lines(out / "calls.txt"), 8);
  std::string calls = read_file(out / "calls.txt");
  EXPECT_NE(calls.find("train --task door-open --variant fixed --method lagea --seed 2 --run-dir"),
            std::string::npos)
      << calls;
  EXPECT_NE(calls.find("--set train.warmup=7 --steps 100 --threads 1"), std::string::npos);
  for (const auto& o : collect_sweep(p)) EXPECT_TRUE(o.finished) << o.run.dir;
  run_sweep(p, stderr);  // everything finished: nothing runs again
  EXPECT_EQ(lines(out / "calls.txt"), 8);
}

TEST(Sweep, ResumesARunThatHasACheckpoint) {
  fs::path out = fresh_dir("lagea_sweep_resume");
  SweepPlan p = plan_in(out);
  p.methods = {"sac"}, p.tasks = {"reach"}, p.seeds = {1};
  p.program = fake_trainer(out).string();
  fs::path run = out / "reach__sac__1";
  write_summary(run, 0, /*interrupted=*/true);
  fs::create_directories(RunDir{run}.checkpoints());
  std::ofstream(RunDir{run}.latest_checkpoint()) << "x";
  run_sweep(p, stderr);
  EXPECT_NE(read_file(out / "calls.txt").find("train --resume " + run.string() + " --steps 100"),
            std::string::npos);
}

TEST(Sweep, AStopSignalReachesTheChildrenAndEndsTheSweep) {
  fs::path out = fresh_dir("lagea_sweep_stop");
  SweepPlan p = plan_in(out);  // 8 runs, 2 at a time
  fs::path script = out / "slow_train.sh";
  std::ofstream(script) << "#!/bin/sh\n"
                           "trap 'echo stopped >> "
                        << (out / "stops.txt").string()
                        << "; exit 0' INT\n"
                           "sleep 30 & wait\n";
  ::chmod(script.c_str(), 0755);
  p.program = script.string();
  auto start = std::chrono::steady_clock::now();
  bool stopped = false;
  std::thread sweep([&] { stopped = run_sweep(p, stderr); });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::pthread_kill(sweep.native_handle(), SIGINT);
  sweep.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  EXPECT_EQ(lines(out / "stops.txt"), 2);  // both running children were told; no new ones
  EXPECT_TRUE(stopped);                    // `lagea sweep` then exits with 3
  for (const auto& o : collect_sweep(p)) EXPECT_FALSE(o.finished);
}

TEST(Sweep, AFailedRunIsNotCountedAsFinished) {
  SweepPlan p = plan_in(fresh_dir("lagea_sweep_fail"));
  p.tasks = {"reach"}, p.seeds = {1};  // p.program is /bin/false
  EXPECT_FALSE(run_sweep(p, stderr));  // failed, not stopped
  for (const auto& o : collect_sweep(p)) EXPECT_FALSE(o.finished);
  EXPECT_NE(results_markdown(load_sweep(p)).find("| reach | – | – |"), std::string::npos);
}

TEST(Sweep, RefusesABadPlan) {
  SweepPlan p = plan_in(fresh_dir("lagea_sweep_bad"));
  auto sweep_error = [](SweepPlan plan) { return error_of([&] { run_sweep(plan, stderr); }); };
  SweepPlan bad_method = p;
  bad_method.methods = {"sac", "dqn"};
  EXPECT_NE(sweep_error(bad_method).find("unknown method 'dqn'"), std::string::npos);
  SweepPlan bad_task = p;
  bad_task.tasks = {"fly"};
  EXPECT_NE(sweep_error(bad_task).find("fly"), std::string::npos);
  SweepPlan no_steps = p;
  no_steps.steps = 0;
  EXPECT_NE(sweep_error(no_steps).find("--steps 0"), std::string::npos);
  SweepPlan bad_set = p;
  bad_set.sets = {"sac.hiden=3"};
  EXPECT_NE(sweep_error(bad_set).find("sac.hiden"), std::string::npos);
  SweepPlan no_seeds = p;
  no_seeds.seeds.clear();
  EXPECT_NE(sweep_error(no_seeds).find("at least one"), std::string::npos);
}

// The plan is saved in the sweep directory; another plan into it is refused before any run.
TEST(Sweep, RefusesADirectoryMadeByAnotherPlan) {
  fs::path out = fresh_dir("lagea_sweep_other_plan");
  SweepPlan p = plan_in(out);
  p.program = fake_trainer(out).string();
  run_sweep(p, stderr);
  SweepPlan other = p;
  other.seeds = {1, 3};
  EXPECT_NE(error_of([&] { run_sweep(other, stderr); }).find("its seeds are 1,2, not 1,3"),
            std::string::npos);
  EXPECT_EQ(lines(out / "calls.txt"), 8);  // nothing trained
  EXPECT_FALSE(fs::exists(out / "reach__sac__3"));
}

}  // namespace
}  // namespace lagea::experiments

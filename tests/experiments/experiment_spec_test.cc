#include "experiments/experiment_spec.h"

#include <gtest/gtest.h>

#include "experiments/report.h"
#include "experiments/report_scores.h"
#include "experiments/run_dir.h"
#include "experiments/sweep_plan_file.h"
#include "sweep_fixtures.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

// Every spec in the repository parses and each of its arms is a valid sweep plan (methods,
// tasks, --set overrides), so a spec is tested the moment it is added.
TEST(ExperimentSpec, EveryRepositorySpecIsAValidSweepOfEachArm) {
  auto specs = list_experiments(LAGEA_EXPERIMENTS_DIR);
  ASSERT_GE(specs.size(), 5u);
  for (const auto& spec : specs) {
    EXPECT_FALSE(spec.reproduces.empty()) << spec.name;
    EXPECT_FALSE(spec.description.empty()) << spec.name;
    for (SweepPlan p : experiment_plans(spec, "/tmp/x", {})) {
      p.program = "/bin/true";
      EXPECT_NO_THROW(check_sweep_plan(p)) << spec.name << " " << p.out;
    }
  }
  EXPECT_EQ(find_experiment(LAGEA_EXPERIMENTS_DIR, "mt10").tasks.size(), 10u);
}

constexpr const char* kTwoArms = R"(
reproduces = "a test table"
description = "two arms"
tasks = ["reach"]
seeds = [1, 2]
steps = 1000
sets = ["eval.every=100"]
[[arm]]
name = "full"
method = "lagea"
[[arm]]
name = "uniform"
methods = ["lagea", "sac"]
sets = ["shaping.key_frames.mode=uniform"]
)";

TEST(ExperimentSpec, EachArmIsASweepInItsDirectoryWithItsOverrides) {
  ExperimentSpec s = parse_experiment(kTwoArms, "two");
  ASSERT_EQ(s.arms.size(), 2u);
  auto plans = experiment_plans(s, "out", {});
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(plans[0].out, fs::path("out/full"));
  EXPECT_EQ(plans[1].methods, (std::vector<std::string>{"lagea", "sac"}));
  EXPECT_EQ(plans[1].sets,
            (std::vector<std::string>{"eval.every=100", "shaping.key_frames.mode=uniform"}));
  EXPECT_EQ(plans[0].steps, 1000);
  auto tried = experiment_plans(s, "out", {300, {7}});
  EXPECT_EQ(tried[1].steps, 300);
  EXPECT_EQ(tried[1].seeds, (std::vector<int64_t>{7}));
  EXPECT_EQ(arm_label(s.arms[0], "lagea"), "full");
  EXPECT_EQ(arm_label(s.arms[1], "sac"), "uniform:sac");
  // a spec of methods alone is one unnamed arm in the experiment directory itself
  ExperimentSpec one = parse_experiment(
      "reproduces='t'\ndescription='d'\ntasks=['reach']\nseeds=[1]\nsteps=5\nmethods=['sac']",
      "one");
  EXPECT_EQ(experiment_plans(one, "out", {})[0].out, fs::path("out"));
  EXPECT_EQ(arm_label(one.arms[0], "sac"), "sac");
}

TEST(ExperimentSpec, RefusesABadSpecNamingWhatIsWrong) {
  auto error = [](const std::string& text) {
    return error_of([&] { parse_experiment(text, "bad"); });
  };
  const std::string base = "tasks=['reach']\nseeds=[1]\nsteps=5\n";
  EXPECT_NE(error("taks=['reach']\nseeds=[1]\nsteps=5\nmethods=['sac']")
                .find("unknown key 'taks' (did you mean 'tasks'?)"),
            std::string::npos);
  EXPECT_NE(error(base).find("no `methods` and no [[arm]]"), std::string::npos);
  EXPECT_NE(error(base + "methods=['sac']\n[[arm]]\nname='a'\nmethod='sac'").find("both"),
            std::string::npos);
  EXPECT_NE(error(base + "[[arm]]\nmethod='sac'\n[[arm]]\nname='b'\nmethod='sac'")
                .find("each needs a name"),
            std::string::npos);
  EXPECT_NE(error(base + "[[arm]]\nname='a'\nmethod='sac'\n[[arm]]\nname='a'\nmethod='lagea'")
                .find("two arms named 'a'"),
            std::string::npos);
  EXPECT_NE(error("tasks=['reach']\nseeds=[1]\nmethods=['sac']").find("steps must be"),
            std::string::npos);
  EXPECT_NE(error(base + "methods='sac'").find("'methods' must be an array"), std::string::npos);
  EXPECT_NE(
      error_of([] { find_experiment(LAGEA_EXPERIMENTS_DIR, "mt11"); }).find("did you mean 'mt10'"),
      std::string::npos);
}

// An experiment directory's report shows each arm's runs under the arm's label, and knows the
// method each ran.
TEST(ExperimentSpec, ReportLabelsEachArmsRuns) {
  fs::path out = fresh_dir("lagea_experiment_report");
  ExperimentSpec s = parse_experiment(kTwoArms, "two");
  write_file_atomic(experiment_file(out), kTwoArms);
  for (SweepPlan p : experiment_plans(s, out, {})) {
    p.program = "/bin/true";
    save_or_check_plan(p);
    for (const auto& r : sweep_runs(p)) write_summary(r.dir, r.method == "sac" ? 0 : 1);
  }
  Benchmark b = load_benchmark({out});
  EXPECT_EQ(b.methods, (std::vector<std::string>{"full", "uniform:lagea", "uniform:sac"}));
  ASSERT_EQ(b.runs.size(), 6u);
  EXPECT_EQ(b.runs.back().provenance.method, "sac");
  std::string md = results_markdown(b);
  EXPECT_NE(md.find("| Task | full | uniform:lagea | uniform:sac |"), std::string::npos) << md;
  EXPECT_NE(md.find("| reach | 100.0 (0.0) | 100.0 (0.0) | 0.0 (0.0) |"), std::string::npos) << md;
}

}  // namespace
}  // namespace lagea::experiments

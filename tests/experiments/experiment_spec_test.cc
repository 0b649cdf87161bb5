#include "experiments/experiment_spec.h"

#include <gtest/gtest.h>

#include "core/files.h"
#include "experiments/report.h"
#include "experiments/report_scores.h"
#include "experiments/report_viewpoints.h"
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
  ASSERT_GE(specs.size(), 9u);
  for (const auto& spec : specs) {
    EXPECT_FALSE(spec.reproduces.empty()) << spec.name;
    EXPECT_FALSE(spec.description.empty()) << spec.name;
    ExperimentOverrides endpoints;  // an external model's parameter: a server URL
    for (const auto* p : required_params(spec)) endpoints.params[p->name] = "http://127.0.0.1:1/v1";
    for (SweepPlan p : experiment_plans(spec, "/tmp/x", endpoints)) {
      p.program = "/bin/true";
      EXPECT_NO_THROW(check_sweep_plan(p)) << spec.name << " " << p.out;
    }
  }
  EXPECT_EQ(find_experiment(LAGEA_EXPERIMENTS_DIR, "mt10").tasks.size(), 10u);
  EXPECT_EQ(find_experiment(LAGEA_EXPERIMENTS_DIR, "viewpoints").zero_shot.arm, "corner2");
}

constexpr const char* kWithParams = R"(
reproduces = "a test of parameters"
description = "one external model"
tasks = ["reach"]
seeds = [1]
steps = 1000
sets = ["feedback.model={model}"]
[params.server]
about = "a chat server's base URL"
[params.model]
about = "its model name"
default = "Qwen2.5-VL-3B-Instruct"
[[arm]]
name = "vlm"
method = "lagea"
sets = ["feedback.vlm=openai:{server}"]
tasks = ["push", "door-open"]
variant = "random"
)";

// A parameter without a default must be given; given ones fill `{NAME}` in the spec's and the
// arm's overrides, the rest take their defaults; unknown names are refused with the nearest.
TEST(ExperimentSpec, ParametersFillTheOverridesAndAMissingOneIsRefusedNamingIt) {
  ExperimentSpec s = parse_experiment(kWithParams, "p");
  ASSERT_EQ(required_params(s).size(), 1u);
  EXPECT_EQ(required_params(s)[0]->name, "server");
  EXPECT_NE(error_of([&] {
              experiment_plans(s, "out", {});
            }).find("experiment p needs --param server=VALUE: a chat server's base URL"),
            std::string::npos);
  ExperimentOverrides o;
  o.params = parse_param_flags({"server=http://h:1/v1"});
  o.sets = {"sac.hidden=32"};
  auto plans = experiment_plans(s, "out", o);
  EXPECT_EQ(plans[0].sets,
            (std::vector<std::string>{"feedback.model=Qwen2.5-VL-3B-Instruct",
                                      "feedback.vlm=openai:http://h:1/v1", "sac.hidden=32"}));
  EXPECT_EQ(plans[0].tasks, (std::vector<std::string>{"push", "door-open"}));  // the arm's own
  EXPECT_EQ(plans[0].variant, "random");
  o.tasks = {"reach"};
  EXPECT_EQ(experiment_plans(s, "out", o)[0].tasks, (std::vector<std::string>{"reach"}));
  o.params["sever"] = "x";
  EXPECT_NE(error_of([&] { experiment_plans(s, "out", o); }).find("did you mean 'server'"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_param_flags({"server"}); }).find("not NAME=VALUE"),
            std::string::npos);
  std::string undeclared = kWithParams;
  undeclared.replace(undeclared.find("{model}"), 7, "{modle}");
  EXPECT_NE(error_of([&] { parse_experiment(undeclared, "p"); }).find("'{modle}'"),
            std::string::npos);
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

// An experiment directory as `lagea experiment run` leaves it: the spec, each arm's plan, and a
// finished run of every (task, method, seed) with the final success `success(plan, run)`.
template <typename Success>
void write_experiment(const fs::path& out, const std::string& spec, Success success) {
  write_file_atomic(experiment_file(out), spec);
  for (SweepPlan p : experiment_plans(parse_experiment(spec, out.filename().string()), out, {})) {
    p.program = "/bin/true";
    save_or_check_plan(p);
    for (const auto& r : sweep_runs(p)) write_summary(r.dir, success(p, r));
  }
}

// An experiment directory's report shows each arm's runs under the arm's label, and knows the
// method each ran.
TEST(ExperimentSpec, ReportLabelsEachArmsRuns) {
  fs::path out = fresh_dir("lagea_experiment_report");
  write_experiment(out, kTwoArms, [](const SweepPlan&, const SweepRun& r) {
    return r.method == "sac" ? 0.0 : 1.0;
  });
  Benchmark b = load_benchmark({out});
  EXPECT_EQ(b.methods, (std::vector<std::string>{"full", "uniform:lagea", "uniform:sac"}));
  ASSERT_EQ(b.runs.size(), 6u);
  EXPECT_EQ(b.runs.back().provenance.method, "sac");
  std::string md = results_markdown(b);
  EXPECT_NE(md.find("| Task | full | uniform:lagea | uniform:sac |"), std::string::npos) << md;
  EXPECT_NE(md.find("| reach | 100.0 (0.0) | 100.0 (0.0) | 0.0 (0.0) |"), std::string::npos) << md;
}

constexpr const char* kViewpoints = R"(
reproduces = "a viewpoint table"
description = "two cameras"
tasks = ["reach"]
seeds = [1, 2]
steps = 1000
[[arm]]
name = "corner2"
method = "lagea"
[[arm]]
name = "topview"
method = "lagea"
sets = ["frames.camera=topview"]
[zero_shot]
arm = "corner2"
cameras = ["topview", "corner"]
)";

// A viewpoint experiment's report has the zero-shot table: the trained arm's scores under each
// held-out camera (the same episodes), and says why.
TEST(ExperimentSpec, ViewpointReportHasTheZeroShotTableOfTheTrainedArm) {
  fs::path out = fresh_dir("lagea_experiment_viewpoints");
  write_experiment(out, kViewpoints, [](const SweepPlan& p, const SweepRun&) {
    return p.out.filename() == "corner2" ? 1.0 : 0.0;
  });
  Benchmark b = load_benchmark({out});
  EXPECT_EQ(b.zero_shot_arm, "corner2");
  std::string md = to_markdown(Document{viewpoint_section(b)}, out);
  EXPECT_NE(md.find("| Task | corner2 (trained) | topview (zero-shot) | corner (zero-shot) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| reach | 100.0 (0.0) | 100.0 (0.0) | 100.0 (0.0) |"), std::string::npos);
  EXPECT_NE(md.find("never on pixels"), std::string::npos);
  EXPECT_TRUE(viewpoint_section(Benchmark{}).empty());  // not a viewpoint experiment
  EXPECT_NE(error_of([] {
              std::string bad = kViewpoints;
              parse_experiment(bad.replace(bad.find("arm = \"corner2\""), 15, "arm = \"c\""), "v");
            }).find("[zero_shot] arm 'c'"),
            std::string::npos);
}

}  // namespace
}  // namespace lagea::experiments

#include "experiments/report.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/files.h"
#include "experiments/report_aggregates.h"
#include "experiments/run_config.h"
#include "experiments/run_dir.h"
#include "experiments/sweep_plan_file.h"
#include "sweep_fixtures.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

// A finished run directory as `lagea train` leaves it: summary.json, eval.csv (evaluations
// every 100 steps, 0.6 s of wall-clock a step), config.toml and where.jsonl.
void write_run(const fs::path& root, const std::string& task, const std::string& method, int seed,
               const std::vector<double>& success) {
  fs::path dir = root / fmt::format("{}__{}__{}", task, method, seed);
  fs::create_directories(dir);
  RunDir run{dir};
  nlohmann::json summary = {{"task", task},           {"method", method},
                            {"seed", seed},           {"variant", "fixed"},
                            {"steps", 500},           {"interrupted", false},
                            {"wall_s", 300.0},        {"eval_success", success.back()},
                            {"eval_success_any", 1.0}};
  std::ofstream(run.summary()) << summary.dump();
  std::ofstream eval(run.eval());
  eval << "step,episodes,success,success_any,return,wall_s\n";
  for (size_t i = 0; i < success.size(); ++i) {
    int step = 100 * (i + 1);
    eval << step << ",1," << success[i] << ",1,0," << 0.6 * step << "\n";
  }
  std::ofstream(run.config()) << "[feedback]\nvlm = \"builtin\"\n";
  std::ofstream(run.where()) << R"({"host": "testhost", "cpu": "Test CPU x2", "commit": "abc1234"})"
                             << "\n";
}

// reach: sac fails, lagea converges (eval 2 and 3); push: each method solves one seed
fs::path fixture_runs() {
  fs::path root = fresh_dir("lagea_report_runs");
  write_run(root, "reach", "sac", 1, {0, 0, 0, 0, 0});
  write_run(root, "reach", "sac", 2, {0, 0, 0, 0, 0});
  write_run(root, "reach", "lagea", 1, {0, 1, 1, 1, 1});
  write_run(root, "reach", "lagea", 2, {0, 0, 1, 1, 1});
  write_run(root, "push", "sac", 1, {0, 0, 0, 0, 1});
  write_run(root, "push", "sac", 2, {0, 0, 0, 0, 0});
  write_run(root, "push", "lagea", 1, {0, 1, 0, 1, 0});
  write_run(root, "push", "lagea", 2, {0, 0, 0, 1, 1});
  return root;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Report, FindsRunsAndTabulatesThemInThePapersLayout) {
  Benchmark b = load_benchmark({fixture_runs()});
  ASSERT_EQ(b.runs.size(), 8u);
  EXPECT_EQ(b.methods, (std::vector<std::string>{"lagea", "sac"}));  // directory order
  EXPECT_EQ(b.tasks, (std::vector<std::string>{"push", "reach"}));
  EXPECT_EQ(b.seeds, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(b.steps, 500);
  std::string md = results_markdown(b);
  EXPECT_TRUE(has(md,
                  "| Task | lagea | sac |\n|---|---|---|\n"
                  "| push | 50.0 (50.0) | 50.0 (50.0) |\n"
                  "| reach | 100.0 (0.0) | 0.0 (0.0) |\n"
                  "| Average | 75.0 (25.0) | 25.0 (25.0) |\n"))
      << md;
  EXPECT_TRUE(has(md, "Final-step success (the paper's and FuRL's protocol) (%)")) << md;
  EXPECT_TRUE(has(md, "| Average | 100.0 (0.0) | 100.0 (0.0) |")) << md;  // any-step
  EXPECT_TRUE(has(md, "8 of 8 runs finished; summed training wall-clock 0.7 h.")) << md;
}

TEST(Report, WritesStatisticsConvergenceAndProvenance) {
  Benchmark b = load_benchmark({fixture_runs()});
  fs::path out = fresh_dir("lagea_report_out");
  ReportFiles files = write_report(b, ReportOptions{}, out);
  std::string md = read_file(files.markdown);
  // pooled final-step scores: lagea {0, 1, 1, 1} (IQM 100, mean 75), sac {1, 0, 0, 0}
  EXPECT_TRUE(has(md, "| lagea | 4 | 100.0 [")) << md;
  EXPECT_TRUE(has(md, "| sac | 4 | 0.0 [")) << md;
  EXPECT_TRUE(has(md, "] | 75.0 [")) << md;
  // P(lagea > sac): push 2/4 pairs, reach 4/4 -> 0.75
  EXPECT_TRUE(has(md, "| lagea | – | 0.75 [")) << md;
  EXPECT_TRUE(has(md, "| sac | 0.25 [")) << md;
  // profile at tau 0: lagea 3 of 4 runs above it
  EXPECT_TRUE(has(md, "| lagea | 0.75 [")) << md;
  // convergence: success >= 0.8 for 3 evaluations in a row
  EXPECT_TRUE(has(md, "| reach | lagea | 1 | 5 | 200 | 2.0 |")) << md;
  EXPECT_TRUE(has(md, "| reach | lagea | 2 | 5 | 300 | 3.0 |")) << md;
  EXPECT_TRUE(has(md, "| push | lagea | 1 | 5 | not converged | – |")) << md;
  EXPECT_TRUE(has(md, "| reach | lagea | 2 of 2 | 250 | 2.5 |")) << md;
  EXPECT_TRUE(has(md, "| push | sac | 0 of 2 | – | – |")) << md;
  EXPECT_TRUE(has(md, "Measured on: testhost (Test CPU x2).")) << md;
  // what produced the numbers (hand-made runs are no sweep's: no --set overrides known)
  EXPECT_TRUE(has(md,
                  "| Method | feedback source | image encoder | text encoder | env steps | "
                  "build | --set overrides |"))
      << md;
  EXPECT_TRUE(has(md, "| abc1234 | see its config.toml (not a sweep's run) |")) << md;
  EXPECT_TRUE(has(md,
                  "| lagea | built-in critic: reads simulator state (oracle feedback, not a "
                  "VLM) | pixels | hash | 500 | abc1234 |"))
      << md;
  EXPECT_TRUE(has(md, "| sac | none (the method takes none) | none (no frames) | none | 500 |"))
      << md;
  for (const char* figure :
       {"aggregates", "improvement", "profiles", "learning_curves", "learning_curves_any_step"}) {
    fs::path png = out / "figures" / (std::string(figure) + ".png");
    EXPECT_TRUE(fs::file_size(png) > 1000) << png;
    EXPECT_TRUE(has(md, fmt::format("](figures/{}.png)", figure))) << md;
  }
  // the page stands alone: every figure inside it, nothing fetched
  std::string html = read_file(files.html);
  size_t images = 0;
  for (size_t at = html.find("data:image/png;base64,"); at != std::string::npos;
       at = html.find("data:image/png;base64,", at + 1)) {
    ++images;
  }
  EXPECT_EQ(images, 5u);
  EXPECT_FALSE(has(html, "src=\"figures/"));
  EXPECT_FALSE(has(html, "src=\"http"));
  EXPECT_FALSE(has(html, "<link"));
  EXPECT_TRUE(has(html,
                  "<td>built-in critic: reads simulator state (oracle feedback, not a "
                  "VLM)</td>"));
}

TEST(Report, IsTheSameForTheSameSeed) {
  Benchmark b = load_benchmark({fixture_runs()});
  fs::path out = fresh_dir("lagea_report_same");
  std::string first = read_file(write_report(b, {}, out / "a").markdown);
  std::string second = read_file(write_report(b, {}, out / "b").markdown);
  EXPECT_EQ(first, second);
}

// While a sweep is under way, a task that only some methods have finished stays in the per-task
// tables and out of the statistics across methods, which say so.
TEST(Report, ComparesMethodsOnTheTasksEveryMethodHasFinished) {
  fs::path root = fixture_runs();
  write_run(root, "door-open", "sac", 1, {0, 0, 0, 0, 1});
  fs::path out = fresh_dir("lagea_report_partial");
  std::string md = read_file(write_report(load_benchmark({root}), {}, out).markdown);
  EXPECT_TRUE(has(md, "| door-open | 100.0 (0.0) | – |")) << md;  // sac first: directory order
  EXPECT_TRUE(has(md,
                  "pool the tasks on which every method has a finished run: push, reach. Left out "
                  "until then: door-open."))
      << md;
  EXPECT_TRUE(has(md, "| sac | 4 | 0.0 [")) << md;  // the door-open run is not pooled
  EXPECT_TRUE(has(md, "| lagea | 0.75 [")) << md;   // P(lagea > sac), as without door-open

  fs::path none = fresh_dir("lagea_report_disjoint");
  write_run(none, "reach", "sac", 1, {0, 1});
  write_run(none, "push", "lagea", 1, {0, 1});
  md = read_file(write_report(load_benchmark({none}), {}, out / "disjoint").markdown);
  EXPECT_TRUE(has(md, "No task has a finished run of every method yet")) << md;
  EXPECT_FALSE(has(md, "## IQM")) << md;
  EXPECT_TRUE(has(md, "## Learning curves")) << md;
}

// A run in its first session has config.toml and eval.csv but no summary.json yet (train
// writes it as a session ends): the report reads who it is from config.toml, draws its curve,
// keeps it out of the tables and says how far it has been evaluated.
TEST(Report, ReadsARunInItsFirstSessionFromItsConfig) {
  fs::path root = fixture_runs();
  fs::path dir = root / "door-open-lagea-seed3";
  write_run(dir.parent_path(), "door-open", "lagea", 3, {0, 1, 1});
  fs::rename(root / "door-open__lagea__3", dir);
  fs::remove(RunDir{dir}.summary());
  RunConfig c;
  c.env.task = "door-open", c.train.method = "lagea", c.env.seed = 3;
  write_file_atomic(RunDir{dir}.config(), to_toml(c));
  Benchmark b = load_benchmark({root});
  EXPECT_EQ(b.runs.size(), 9u);
  EXPECT_EQ(b.tasks.front(), "door-open");  // directory order
  std::string md = read_file(write_report(b, {}, fresh_dir("lagea_report_first")).markdown);
  EXPECT_TRUE(has(md, "| door-open | – | – |")) << md;
  EXPECT_TRUE(has(md,
                  "8 of 9 runs finished; summed training wall-clock 0.7 h. Evaluated so far, not "
                  "finished: lagea on door-open seed 3 at 300 steps."))
      << md;
  EXPECT_TRUE(has(md, "Left out until then: door-open.")) << md;
}

// A curve's key says how many seeds it averages where a run has stopped early (a mean over one
// seed beside one over two); a curve whose count changes often gives the range.
TEST(Report, ACurveSaysHowManySeedsItAveragesAtEachStep) {
  fs::path root = fixture_runs();
  write_run(root, "door-open", "lagea", 1, {0, 0, 1, 1, 1});
  write_run(root, "door-open", "lagea", 2, {0, 1, 1});
  Benchmark b = load_benchmark({root});
  Rng rng(1);
  std::map<std::string, std::string> text;
  for (const auto& c : learning_curves(b, Protocol::final_step, {.reps = 10}, rng)) {
    text[c.task + " " + c.method] = seeds_text(c);
    if (c.task == "door-open") EXPECT_EQ(c.seeds, (std::vector<int>{2, 2, 2, 1, 1}));
  }
  EXPECT_EQ(text["door-open lagea"], "2 seeds to 0.3k, then 1");
  EXPECT_EQ(text["reach lagea"], "2 seeds");

  LearningCurve c{"reach", "sac", {1e5, 2e5, 3e5, 4e5}, {}, {3, 2, 2, 1}};
  EXPECT_EQ(seeds_text(c), "3 seeds to 100k, 2 to 300k, then 1");
  c.seeds = {1, 1, 1, 1};
  EXPECT_EQ(seeds_text(c), "1 seed");
  c.seeds = {2, 1, 2, 1};
  EXPECT_EQ(seeds_text(c), "1–2 seeds");
}

// A run whose config labels its method (an experiment arm's run, trained alone) is reported
// under its label, not pooled with the method's own runs.
TEST(Report, NamesARunByItsMethodsLabel) {
  fs::path root = fixture_runs();
  write_run(root, "reach", "lagea", 3, {0, 0, 0, 0, 0});
  RunConfig c;
  c.env.task = "reach", c.train.method = "lagea", c.env.seed = 3;
  c.train.label = "lagea-linear-delta";
  write_file_atomic(RunDir{root / "reach__lagea__3"}.config(), to_toml(c));
  Benchmark b = load_benchmark({root});
  EXPECT_EQ(b.methods, (std::vector<std::string>{"lagea", "sac", "lagea-linear-delta"}));
  int labelled = 0, lagea = 0;
  for (const auto& r : b.runs) {
    labelled += r.outcome.run.method == "lagea-linear-delta";
    lagea += r.outcome.run.method == "lagea";
  }
  EXPECT_EQ(labelled, 1);
  EXPECT_EQ(lagea, 4);
  std::string md = read_file(write_report(b, {}, fresh_dir("lagea_report_label")).markdown);
  EXPECT_TRUE(has(md, "| lagea-linear-delta |")) << md;
}

// A sweep reported before any run finished: its tables say so, no statistics or figures.
TEST(Report, OfASweepWithNoRunFinishedYetHasItsTablesOnly) {
  fs::path out = fresh_dir("lagea_report_unfinished");
  SweepPlan p = plan_in(out / "sweep");
  save_or_check_plan(p);
  ReportFiles files = write_report(load_benchmark({p.out}), {}, out / "report");
  std::string md = read_file(files.markdown);
  EXPECT_TRUE(has(md, "| reach | – | – |")) << md;
  EXPECT_TRUE(has(md, "0 of 8 runs finished")) << md;
  EXPECT_TRUE(has(md, "No run has finished yet")) << md;
  EXPECT_FALSE(has(md, "![")) << md;
}

// A committed results.csv (a sweep's final numbers) is read back as its runs: the same tables
// as from the run directories, no curves or convergence; a file that is no results.csv is
// refused naming it.
TEST(Report, ReadsAResultsCsvAsItsRuns) {
  Benchmark from_dirs = load_benchmark({fixture_runs()});
  std::vector<SweepOutcome> outcomes;
  for (const auto& r : from_dirs.runs) outcomes.push_back(r.outcome);
  fs::path csv = fresh_dir("lagea_report_csv") / "results.csv";
  write_file_atomic(csv, sweep_csv(outcomes));
  Benchmark b = load_benchmark({csv});
  EXPECT_EQ(results_markdown(b), results_markdown(from_dirs));
  std::string md = read_file(write_report(b, {}, csv.parent_path() / "report").markdown);
  EXPECT_TRUE(has(md, "no learning curves or convergence")) << md;
  EXPECT_TRUE(has(md, "| lagea | 4 | 100.0 [")) << md;
  write_file_atomic(csv, "task,method\nreach,sac\n");
  EXPECT_TRUE(has(error_of([&] { load_benchmark({csv}); }), "not a results.csv"));
  write_file_atomic(csv, sweep_csv(outcomes) + "reach,sac,x,1,5,0,0,0,-1,1.0\n");
  EXPECT_TRUE(has(error_of([&] { load_benchmark({csv}); }), "line 10"));
}

TEST(Report, RefusesADirectoryWithoutRuns) {
  fs::path empty = fresh_dir("lagea_report_empty");
  EXPECT_TRUE(has(error_of([&] { load_benchmark({empty}); }), "holds no run"));
}

}  // namespace
}  // namespace lagea::experiments

#include "experiments/trainer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "experiments/launch.h"
#include "experiments/stage_clock.h"
#include "point_mass.h"
#include "run_columns.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

// The learner tests' point mass behind the loop's environment interface.
class PointMassEnv final : public TrainEnv {
 public:
  int obs_dim() const override { return testing::PointMass::kObsDim; }
  int action_dim() const override { return testing::PointMass::kActionDim; }
  EnvStep reset(uint64_t seed) override {
    auto o = env_.reset(seed);
    return {{o.begin(), o.end()}};
  }
  EnvStep step(std::span<const float> action) override {
    float r = env_.step(action);
    auto o = env_.obs();
    return {.obs = {o.begin(), o.end()},
            .reward = r,
            .truncated = env_.done(),
            .success = env_.success()};
  }
  bool fixed_goal() const override { return false; }

 private:
  testing::PointMass env_;
};

// The point mass, but every third episode's simulation "diverges" at its fifth step.
class DivergingEnv final : public TrainEnv {
 public:
  int obs_dim() const override { return inner_.obs_dim(); }
  int action_dim() const override { return inner_.action_dim(); }
  EnvStep reset(uint64_t seed) override {
    ++episodes_, steps_ = 0;
    return inner_.reset(seed);
  }
  EnvStep step(std::span<const float> action) override {
    EnvStep s = inner_.step(action);
    if (++steps_ == 5 && episodes_ % 3 == 0) s.diverged = s.truncated = true;
    return s;
  }
  bool fixed_goal() const override { return false; }

 private:
  PointMassEnv inner_;
  int episodes_ = 0, steps_ = 0;
};

// Tiny networks and batches so hundreds of updates take about a second.
RunConfig tiny_config(int64_t steps) {
  RunConfig c;
  configure(c, "",
            {"sac.hidden=16", "sac.batch_size=16", "replay.capacity=2000", "train.warmup=50",
             "eval.every=100", "eval.episodes_random=3", "train.checkpoint_every=1000",
             fmt::format("train.steps={}", steps)});
  return c;
}

class TrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            (std::string("lagea_trainer_") +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  TrainResult run(const fs::path& dir, int64_t steps, bool resume = false, bool restart = false) {
    TrainOptions o;
    o.config = tiny_config(steps);
    o.run_dir = dir;
    o.resume = resume;
    o.restart = restart;
    o.out = nullptr;
    o.make_env = [](const env::EnvConfig&) { return std::make_unique<PointMassEnv>(); };
    return train(std::move(o));
  }

  fs::path root_;
};

std::vector<float> agent_parameters(const fs::path& dir) {
  RunConfig c = tiny_config(1);
  learn::Sac agent(c.sac, testing::PointMass::kObsDim, testing::PointMass::kActionDim, 0);
  agent.restore(learn::ArchiveReader(RunDir{dir}.latest_checkpoint().string()), "agent.");
  return agent.parameters();
}

TEST_F(TrainerTest, WritesEveryRunDirectoryFile) {
  RunDir dir{root_ / "run"};
  TrainResult r = run(dir.root, 250);
  EXPECT_EQ(r.steps, 250);
  EXPECT_EQ(r.episodes, 12);  // 20-step episodes
  for (const auto& f : {dir.config(), dir.metrics(), dir.eval(), dir.summary(), dir.curves_png(),
                        dir.latest_checkpoint()}) {
    EXPECT_TRUE(fs::exists(f)) << f;
  }
  EXPECT_EQ(read_csv(dir.metrics()).rows.size(), 12u);
  // evaluations at 100 and 200, and the closing one at 250
  auto eval = read_csv(dir.eval());
  ASSERT_EQ(eval.rows.size(), 3u);
  EXPECT_EQ(eval.rows[2][eval.column("step")], 250);
  EXPECT_NE(read_file(dir.summary()).find("\"steps\": 250"), std::string::npos);
  EXPECT_NE(read_file(dir.config()).find("batch_size = 16"), std::string::npos);
}

// The main thread's stages add up to the episode's wall time (sps): the breakdown accounts for
// all of a step's time. summary.json has the session's breakdown.
TEST_F(TrainerTest, StageTimesAddUpToTheEpisodesWallTime) {
  RunDir dir{root_ / "run"};
  run(dir.root, 250);
  CsvTable m = read_csv(dir.metrics());
  const auto& stages = StageClock::columns();
  for (size_t row = 0; row < m.rows.size(); ++row) {
    double sum = 0;
    for (size_t i = 0; i < StageClock::kStages; ++i) sum += m.rows[row][m.column(stages[i])];
    double wall_ms = 1000.0 / m.rows[row][m.column("sps")];
    EXPECT_NEAR(sum, wall_ms, 1e-6 * wall_ms) << "episode " << row;  // one interval, split
  }
  auto summary = nlohmann::json::parse(read_file(dir.summary()));
  EXPECT_GT(summary["ms_per_step"]["sac"].get<double>(), 0.0);
  EXPECT_EQ(summary["ms_per_step"].size(), stages.size());
}

TEST_F(TrainerTest, ResumeContinuesBitIdentically) {
  fs::path straight = root_ / "straight", split = root_ / "split";
  run(straight, 600);
  run(split, 310);  // stops mid-episode and before the 400 evaluation
  EXPECT_EQ(run(split, 600, /*resume=*/true).resumed_from, 310);
  EXPECT_EQ(agent_parameters(straight), agent_parameters(split));
  EXPECT_EQ(deterministic_columns(RunDir{straight}.metrics()),
            deterministic_columns(RunDir{split}.metrics()));
  EXPECT_EQ(deterministic_columns(RunDir{straight}.eval()),
            deterministic_columns(RunDir{split}.eval()));
}

// Killed before its first checkpoint (here: the checkpoint deleted, logs and a stale
// feedback.jsonl left behind), the run restarts from step 0 and ends as an uninterrupted one.
TEST_F(TrainerTest, RestartedRunEqualsAnUninterruptedOne) {
  fs::path straight = root_ / "straight", killed = root_ / "killed";
  run(straight, 300);
  run(killed, 300);
  fs::remove_all(RunDir{killed}.checkpoints());
  std::ofstream(RunDir{killed}.feedback()) << "{\"stale\": true}\n";
  EXPECT_EQ(run(killed, 300, /*resume=*/false, /*restart=*/true).resumed_from, 0);
  EXPECT_EQ(agent_parameters(straight), agent_parameters(killed));
  EXPECT_EQ(deterministic_columns(RunDir{straight}.metrics()),
            deterministic_columns(RunDir{killed}.metrics()));
  EXPECT_FALSE(fs::exists(RunDir{killed}.feedback()));
}

TEST_F(TrainerTest, ResumeToFewerStepsThanDoneIsRefused) {
  fs::path dir = root_ / "run";
  run(dir, 300);
  try {
    run(dir, 200, /*resume=*/true);
    FAIL() << "resuming to 200 of 300 done steps was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("done 300 already"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_csv(RunDir{dir}.metrics()).rows.size(), 15u);  // untouched
}

// A run whose log was written by a build with other columns is refused, its files unchanged:
// appending this build's rows would leave a CSV of two layouts.
TEST_F(TrainerTest, ResumeRefusesALogOfOtherColumns) {
  fs::path dir = root_ / "run";
  run(dir, 300);
  const fs::path metrics = RunDir{dir}.metrics();
  std::string text = read_file(metrics);
  text.replace(0, text.find(','), "env_step");  // the first column renamed
  std::ofstream(metrics, std::ios::binary) << text;
  try {
    run(dir, 400, /*resume=*/true);
    FAIL() << "resumed onto a metrics.csv of other columns";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not the ones this build writes"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_file(metrics), text);
}

// A run logged by a build without eval.csv's last two columns resumes on this one: the file gets
// this build's header, its rows keep their values with nan (not measured) in the new columns,
// and the resumed evaluations fill them.
TEST_F(TrainerTest, ResumeWidensALogWhoseColumnsThisBuildExtends) {
  fs::path dir = root_ / "run";
  run(dir, 300);
  const fs::path eval = RunDir{dir}.eval();
  const CsvTable before = read_csv(eval);
  std::string old_layout;
  std::istringstream lines(read_file(eval));
  for (std::string line; std::getline(lines, line);) {
    for (int cut = 0; cut < 2; ++cut) line.erase(line.rfind(','));
    old_layout += line + "\n";
  }
  std::ofstream(eval, std::ios::binary) << old_layout;
  run(dir, 400, /*resume=*/true);
  const CsvTable after = read_csv(eval);
  EXPECT_EQ(after.header, before.header);
  // evaluations at 100 and 200 from the first session (its closing one at 300 came after the
  // checkpoint), then 300 and the closing 400
  ASSERT_EQ(after.rows.size(), 4u);
  const int progress = after.column("task_progress"), last = after.column("task_progress_final");
  for (size_t row = 0; row < 2; ++row) {
    EXPECT_TRUE(std::isnan(after.rows[row][progress]) && std::isnan(after.rows[row][last]));
    for (int c = 0; c < progress; ++c) EXPECT_EQ(after.rows[row][c], before.rows[row][c]);
  }
  EXPECT_FALSE(std::isnan(after.rows[3][progress]) || std::isnan(after.rows[3][last]));
}

// Two processes on one run would interleave their log rows; the second is refused by name.
TEST_F(TrainerTest, ARunDirInUseIsRefusedNamingTheHolder) {
  fs::path dir = root_ / "run";
  run(dir, 100);
  RunDirLock held(RunDir{dir});
  try {
    run(dir, 200, /*resume=*/true);
    FAIL() << "a locked run directory was trained";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("in use by process " + std::to_string(::getpid())),
              std::string::npos)
        << e.what();
  }
}

// A divergence ends its episode, is counted in metrics.csv and summary.json, and training goes on.
TEST_F(TrainerTest, DivergenceEndsTheEpisodeNotTheRun) {
  TrainOptions o;
  o.config = tiny_config(250);
  o.run_dir = root_ / "run";
  o.out = nullptr;
  o.make_env = [](const env::EnvConfig&) { return std::make_unique<DivergingEnv>(); };
  TrainResult r = train(std::move(o));
  EXPECT_EQ(r.steps, 250);
  CsvTable metrics = read_csv(RunDir{root_ / "run"}.metrics());
  int diverged = 0;
  for (const auto& row : metrics.rows) {
    bool d = row[metrics.column("diverged")] == 1.0;
    diverged += d;
    EXPECT_EQ(row[metrics.column("length")], d ? 5 : 20);
  }
  EXPECT_GE(diverged, 3);
  EXPECT_EQ(r.diverged_episodes, diverged);
  EXPECT_NE(read_file(RunDir{root_ / "run"}.summary())
                .find(fmt::format("\"diverged_episodes\": {}", diverged)),
            std::string::npos);
}

TEST_F(TrainerTest, RefusesTruncatedCheckpointOnResume) {
  fs::path dir = root_ / "run";
  run(dir, 120);
  auto ckpt = RunDir{dir}.latest_checkpoint();
  fs::resize_file(ckpt, fs::file_size(ckpt) - 100);
  try {
    run(dir, 200, /*resume=*/true);
    FAIL() << "resumed from a truncated checkpoint";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST_F(TrainerTest, RefusesCorruptCheckpointOnResume) {
  fs::path dir = root_ / "run";
  run(dir, 120);
  auto ckpt = RunDir{dir}.latest_checkpoint();
  {
    std::fstream f(ckpt, std::ios::in | std::ios::out | std::ios::binary);
    auto middle = static_cast<std::streamoff>(fs::file_size(ckpt) / 2);
    f.seekg(middle);
    char byte = static_cast<char>(f.get() ^ 0x20);
    f.seekp(middle);
    f.put(byte);
  }
  EXPECT_THROW(run(dir, 200, /*resume=*/true), Error);
}

}  // namespace
}  // namespace lagea::experiments

namespace lagea::experiments {
namespace {

// What `lagea train --task reach --variant fixed --steps 600 ...` does, through the same library
// calls, on the real Meta-World environment.
TEST(TrainReach, ShortRunThroughTheCommandPathWritesEveryFile) {
  auto root = std::filesystem::temp_directory_path() / "lagea_train_reach_test";
  std::filesystem::remove_all(root);
  TrainArgs args;
  args.task = "reach";
  args.variant = "fixed";
  args.method = "sac";
  args.steps = 600;
  args.threads = 1;
  args.run_dir = root.string();
  args.sets = {"sac.hidden=16", "sac.batch_size=16", "train.warmup=300", "eval.every=600",
               "replay.capacity=1000"};
  TrainOptions options = plan_training(args);
  options.out = nullptr;
  TrainResult r = train(std::move(options));
  EXPECT_EQ(r.steps, 600);
  EXPECT_EQ(r.episodes, 1);  // 500-step episodes
  RunDir dir{root};
  for (const auto& f : {dir.config(), dir.metrics(), dir.eval(), dir.summary(), dir.curves_png(),
                        dir.latest_checkpoint()}) {
    EXPECT_TRUE(std::filesystem::exists(f)) << f;
  }
  auto metrics = read_csv(dir.metrics());
  ASSERT_EQ(metrics.rows.size(), 1u);
  EXPECT_EQ(metrics.rows[0][metrics.column("length")], 500);
  EXPECT_TRUE(std::isfinite(metrics.rows[0][metrics.column("critic_loss")]));
  EXPECT_NE(read_file(dir.config()).find("task = \"reach\""), std::string::npos);
  // the run directory is taken now: starting it again must be refused
  EXPECT_THROW(plan_training(args), Error);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace lagea::experiments

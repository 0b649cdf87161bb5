// `lagea probe-run` on a tiny real training run: the scored episodes are the run's own (its
// traces' seeds, evenly spaced), every one held out, scored by the checkpoint's heads the same
// way twice, and otherwise under another run's checkpoint; a replay that ends otherwise than the
// run's log, a run without a checkpoint and a method without a learned reward are refused.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/files.h"
#include "experiments/episode_traces.h"
#include "experiments/launch.h"
#include "experiments/reward_probe.h"
#include "experiments/run_dir.h"
#include "learn/sac.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

// `method` on reach, three 500-step episodes, tiny networks and frames: seconds.
void train_tiny(const fs::path& dir, const std::string& method, int64_t seed = 0) {
  TrainArgs args;
  args.seed = seed;
  args.task = "reach";
  args.variant = "fixed";
  args.method = method;
  args.steps = 1500;
  args.threads = 1;
  args.run_dir = dir.string();
  args.sets = {"sac.hidden=16",
               "sac.batch_size=16",
               "train.warmup=1000",
               "eval.every=1500",
               "eval.episodes_random=1",
               "replay.capacity=2000",
               "frames.size=16",
               "image_encoder.pixels.preprocess.size=8",
               "text_encoder.hash.dim=192",
               "shaping.heads.hidden=32",
               "shaping.heads.out=16",
               "shaping.ranking.store_capacity=2000",
               "shaping.ranking.sample=16"};
  TrainOptions options = plan_training(args);
  options.out = nullptr;
  train(std::move(options));
}

class RunProbe : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    learn::set_torch_threads(1);
    root_ = fs::temp_directory_path() / fmt::format("lagea_run_probe_test_{}", getpid());
    fs::remove_all(root_);
    train_tiny(root_ / "furl", "furl");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static inline fs::path root_;
};

TEST_F(RunProbe, ScoresTheRunsOwnEpisodesWithItsCheckpointsHeads) {
  const fs::path run = root_ / "furl";
  RewardProbeResult r = probe_run(run, 2, root_ / "feedback.jsonl");
  std::vector<EpisodeTrace> traces = read_episode_traces(RunDir{run}.episodes());
  ASSERT_EQ(traces.size(), 3u);
  // the first and the last episode, all held out
  EXPECT_EQ(r.heldout_seeds, (std::vector<uint64_t>{traces[0].seed, traces[2].seed}));
  EXPECT_TRUE(r.train_seeds.empty());
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[0].variant, "reference");
  EXPECT_EQ(r.rows[1].variant, "furl");
  for (const auto& s : r.rows[1].signals) EXPECT_EQ(s.episodes, 2) << s.signal;
  EXPECT_NE(r.recorded.find("checkpoint at step 1500"), std::string::npos) << r.recorded;
  // the same heads and episodes score the same
  RewardProbeResult again = probe_run(run, 2, root_ / "feedback.jsonl");
  ASSERT_EQ(again.rows[1].signals.size(), r.rows[1].signals.size());
  for (size_t i = 0; i < r.rows[1].signals.size(); ++i) {
    EXPECT_EQ(again.rows[1].signals[i].step_progress, r.rows[1].signals[i].step_progress);
  }
  EXPECT_EQ(again.rows[1].stats, r.rows[1].stats);
  // the same episodes under another run's checkpoint (heads) score otherwise
  const fs::path swapped = root_ / "swapped";
  fs::copy(run, swapped, fs::copy_options::recursive);
  train_tiny(root_ / "seed1", "furl", 1);
  fs::copy_file(RunDir{root_ / "seed1"}.latest_checkpoint(), RunDir{swapped}.latest_checkpoint(),
                fs::copy_options::overwrite_existing);
  RewardProbeResult other = probe_run(swapped, 2, root_ / "feedback.jsonl");
  EXPECT_EQ(other.heldout_seeds, r.heldout_seeds);
  EXPECT_NE(other.rows[1].stats, r.rows[1].stats);
}

TEST_F(RunProbe, AReplayThatEndsOtherwiseThanTheLogIsRefused) {
  const fs::path run = root_ / "tampered";
  fs::copy(root_ / "furl", run, fs::copy_options::recursive);
  // the log now says the first episode succeeded at some step; its replay does not
  const fs::path metrics = RunDir{run}.metrics();
  CsvTable t = read_csv(metrics);
  ASSERT_EQ(t.rows[0][t.column("success_any")], 0);
  std::string text = read_file(metrics);
  size_t row = text.find('\n') + 1;
  size_t cell = row;
  for (int c = 0; c < t.column("success_any"); ++c) cell = text.find(',', cell) + 1;
  text.replace(cell, 1, "1");
  std::ofstream(metrics, std::ios::binary) << text;
  try {
    probe_run(run, 2, root_ / "refused" / "feedback.jsonl");
    FAIL() << "scored a replay that differs from the run";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("replaying episode 0"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root_ / "refused"));  // nothing written
}

// lagea's traces hold each episode's goal-similarity curve: a replay whose frames differ from
// the run's (here: another camera in its config) is refused, though its outcome is the same.
TEST_F(RunProbe, AReplayOfOtherFramesIsRefused) {
  const fs::path run = root_ / "lagea";
  train_tiny(run, "lagea");
  EXPECT_EQ(probe_run(run, 2, root_ / "lagea-probe" / "feedback.jsonl").rows.at(1).variant,
            "lagea");
  const fs::path config = RunDir{run}.config();
  std::string text = read_file(config);
  const std::string camera = "camera = \"\"";
  ASSERT_NE(text.find(camera), std::string::npos);
  text.replace(text.find(camera), camera.size(), "camera = \"topview\"");
  write_file_atomic(config, text);
  try {
    probe_run(run, 2, root_ / "lagea-probe" / "feedback.jsonl");
    FAIL() << "scored frames of another camera";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("similarity"), std::string::npos) << e.what();
  }
}

TEST_F(RunProbe, ARunWithoutCheckpointOrLearnedRewardIsRefused) {
  const fs::path run = root_ / "no-checkpoint";
  fs::copy(root_ / "furl", run, fs::copy_options::recursive);
  fs::remove(RunDir{run}.latest_checkpoint());
  EXPECT_THROW(probe_run(run, 2, root_ / "refused" / "feedback.jsonl"), Error);
  EXPECT_FALSE(fs::exists(root_ / "refused"));  // nothing written
  train_tiny(root_ / "sac", "sac");
  try {
    probe_run(root_ / "sac", 2, root_ / "feedback.jsonl");
    FAIL() << "probed a sac run";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no learned reward"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lagea::experiments

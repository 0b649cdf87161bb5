// `lagea probe-reward` on a real task with a tiny budget: what is scored is the held-out
// episodes only, the scale's two ends calibrate (task progress itself ~1, noise ~0.5 AUC and
// ~0 correlation), and every probed method's terms come out finite.
#include "experiments/reward_probe.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "learn/sac.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

RunConfig tiny_config() {
  RunConfig c;
  configure(c, "",
            {"env.task=reach", "env.variant=fixed", "frames.size=32",
             "image_encoder.pixels.preprocess.size=16", "text_encoder.hash.dim=768",
             "sac.batch_size=32", "shaping.heads.hidden=32", "shaping.heads.out=16",
             "shaping.ranking.store_capacity=2000", "shaping.ranking.sample=32"});
  return c;
}

const SignalScore& signal(const VariantScores& v, const std::string& name) {
  auto it = std::find_if(v.signals.begin(), v.signals.end(),
                         [&](const SignalScore& s) { return s.signal == name; });
  EXPECT_NE(it, v.signals.end()) << v.variant << " has no signal " << name;
  return *it;
}

class RewardProbe : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    learn::set_torch_threads(1);
    RewardProbeConfig probe{
        .epsilons = {0, 1}, .train_episodes = 2, .heldout_episodes = 5, .updates = 20};
    // one per process: ctest runs this suite's tests as parallel processes
    dir_ = fs::temp_directory_path() / fmt::format("lagea_reward_probe_test_{}", getpid());
    result_ = new RewardProbeResult(
        probe_rewards(tiny_config(), probe, {"liv", "lagea"}, dir_ / "feedback"));
  }
  static void TearDownTestSuite() {
    delete result_;
    fs::remove_all(dir_);
  }
  static inline RewardProbeResult* result_ = nullptr;
  static inline fs::path dir_;
};

TEST_F(RewardProbe, ScoresOnlyTheHeldOutEpisodes) {
  const RewardProbeResult& r = *result_;
  ASSERT_EQ(r.train_seeds.size(), 4u);
  ASSERT_EQ(r.heldout_seeds.size(), 10u);
  std::set<uint64_t> train(r.train_seeds.begin(), r.train_seeds.end());
  for (uint64_t s : r.heldout_seeds) EXPECT_FALSE(train.count(s)) << "seed " << s;
  for (const auto& v : r.rows) {
    for (const auto& s : v.signals) EXPECT_EQ(s.episodes, 10) << v.variant << " " << s.signal;
  }
  // the expert succeeds on reach, uniform random actions do not
  EXPECT_EQ(r.heldout_successes, 5);
}

TEST_F(RewardProbe, TaskProgressScoresOneAndNoiseScoresChance) {
  ASSERT_EQ(result_->rows.at(0).variant, "reference");
  const SignalScore& progress = signal(result_->rows[0], "task_progress");
  EXPECT_NEAR(progress.spearman_progress, 1.0, 1e-9);  // its return is T x mean progress
  EXPECT_NEAR(progress.step_progress, 1.0, 1e-9);
  EXPECT_GT(progress.spearman_quality, 0.8);
  EXPECT_GT(progress.auc, 0.9);
  EXPECT_NEAR(signal(result_->rows[0], "task_progress_change").step_delta, 1.0, 1e-9);
  const SignalScore& noise = signal(result_->rows[0], "random");
  EXPECT_NEAR(noise.auc, 0.5, 0.05);
  EXPECT_LT(std::abs(noise.spearman_quality), 0.6);
  EXPECT_LT(std::abs(noise.gap), 0.05);
  // on reach the expert's frames end near the goal image, uniform random ones do not (with 16-px
  // frames and 8-px embeddings the distance ranked them the other way: -0.93)
  const SignalScore& nearness = signal(result_->rows[0], "goal_image_nearness");
  EXPECT_GT(nearness.spearman_quality, 0.5);
  EXPECT_GT(nearness.auc, 0.7);
}

TEST_F(RewardProbe, EveryProbedMethodReportsItsTerms) {
  ASSERT_EQ(result_->rows.size(), 3u);
  EXPECT_EQ(result_->rows[1].variant, "liv");
  EXPECT_EQ(result_->rows[2].variant, "lagea");
  for (const char* name : {"shaping", "vlm_score"}) signal(result_->rows[1], name);
  for (const char* name : {"shaping", "r_goal", "r_fb", "phi", "psi", "phi_delta"}) {
    const SignalScore& s = signal(result_->rows[2], name);
    EXPECT_TRUE(std::isfinite(s.auc) && std::isfinite(s.spearman_quality) &&
                std::isfinite(s.spearman_quality_discounted))
        << name;
  }
  // lagea's reflections went through the feedback channel into its log
  EXPECT_TRUE(fs::exists(dir_ / "feedback" / "lagea.jsonl"));
}

}  // namespace
}  // namespace lagea::experiments

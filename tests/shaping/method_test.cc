// The methods behind make_method on synthetic embeddings: conventions, switches, learning.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>

#include "core/error.h"
#include "shaping/methods.h"
#include "shaping/ranking.h"
#include "shaping/reward.h"

namespace lagea::shaping {
namespace {

const Dims kDims{32, 32, 16};

// Synthetic world: success frames around one direction, failures around another; each row's
// feedback embedding depends on its episode's outcome.
struct World {
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(11);
  at::Tensor success_frame = torch::randn({kDims.image}, gen);
  at::Tensor failure_frame = torch::randn({kDims.image}, gen);
  at::Tensor success_fb = torch::randn({kDims.feedback}, gen);
  at::Tensor failure_fb = torch::randn({kDims.feedback}, gen);
  at::Tensor goal = success_frame + 0.1 * torch::randn({kDims.image}, gen);
  at::Tensor instruction = torch::randn({kDims.text}, gen);

  at::Tensor frames(const at::Tensor& y) {
    at::Tensor w = y.unsqueeze(1);
    return w * success_frame + (1 - w) * failure_frame +
           0.5 * torch::randn({y.size(0), kDims.image}, gen);
  }
  Batch batch(int64_t n, float success_rate, const Method& method) {
    at::Tensor y = (torch::rand({n}, gen) < success_rate).to(torch::kFloat);
    Batch b;
    b.frame_emb_before = frames(y);
    b.frame_emb_after = frames(y);
    at::Tensor w = y.unsqueeze(1);
    b.feedback_emb =
        w * success_fb + (1 - w) * failure_fb + 0.1 * torch::randn({n, kDims.feedback}, gen);
    b.key_weight = torch::ones({n});
    b.success = y;
    b.r_task = torch::where(y > 0.5, torch::full({n}, method.task_reward(true)),
                            torch::full({n}, method.task_reward(false)));
    return b;
  }
  Episode episode(int steps, bool succeed) {
    Episode e;
    at::Tensor y = torch::zeros({steps});
    if (succeed) y.slice(0, steps / 2).fill_(1);
    e.frame_emb = frames(y);
    for (int t = 0; t < steps; ++t) e.success.push_back(y[t].item<float>() > 0.5f);
    return e;
  }
};

std::unique_ptr<Method> make(const std::string& name, World& world, ShapingConfig c = {}) {
  auto m = make_method(name, c, kDims, 5);
  m->set_goal(world.goal, world.instruction);
  return m;
}

// A method's state through a checkpoint file, as the training loop keeps it.
void save(const Method& m, const std::string& path) {
  learn::ArchiveWriter out(path);
  m.save(out, "method");
  out.commit();
}
void load(Method& m, const std::string& path) { m.restore(learn::ArchiveReader(path), "method"); }

// mean <z_t, z_f> on success rows minus failure rows, as reported by lagea
double gap(Method& m, const Batch& b) { return m.update(b, 0).stats.get("discrimination_gap"); }

TEST(MakeMethod, EveryNameBuildsAndUnknownIsAnError) {
  World w;
  for (const auto& name : method_names()) EXPECT_EQ(make(name, w)->name(), name);
  EXPECT_THROW(make_method("dreamer", ShapingConfig{}, kDims, 0), lagea::Error);
}

TEST(MakeMethod, ConventionsPerMethod) {
  World w;
  for (const auto& name : method_names()) {
    auto m = make(name, w);
    bool lagea = name == "lagea";
    EXPECT_EQ(m->task_reward(true), lagea ? 1.0f : 0.0f) << name;
    EXPECT_EQ(m->task_reward(false), -1.0f) << name;
    EXPECT_EQ(find_method(name).inputs.feedback, lagea) << name;
    EXPECT_EQ(find_method(name).inputs.frames, name != "sac") << name;
    bool relay = name == "relay" || name == "furl" || name == "furl-no-goal" || lagea;
    EXPECT_EQ(m->relay() != nullptr, relay) << name;  // lagea: relay.enabled, on by default
  }
}

TEST(Sac, RewardIsTheTaskReward) {
  World w;
  auto m = make_method("sac", ShapingConfig{}, kDims, 0);  // needs no goal and no frames
  Batch b;
  b.r_task = torch::tensor({-1.0f, 0.0f});
  b.success = torch::tensor({0.0f, 1.0f});
  EXPECT_TRUE(torch::equal(m->update(b, 0).reward, b.r_task));
}

TEST(Liv, TaskRewardPlusScaledEncoderCosine) {
  World w;
  auto m = make("liv", w);
  Batch b = w.batch(8, 0.5f, *m);
  at::Tensor x = b.frame_emb_after;
  at::Tensor cos = x.matmul(w.instruction) / (x.norm(2, 1) * w.instruction.norm());
  EXPECT_TRUE(torch::allclose(m->update(b, 0).reward, b.r_task + 0.05 * cos, 1e-5, 1e-6));
}

TEST(Liv, NeedsOneWidthForImageAndText) {
  EXPECT_THROW(make_method("liv", ShapingConfig{}, Dims{32, 16, 16}, 0), lagea::Error);
}

TEST(Method, BadBatchShapesAndMissingGoalAreErrors) {
  World w;
  auto m = make("lagea", w);
  Batch b = w.batch(8, 0.5f, *m);
  b.frame_emb_after = torch::zeros({8, 7});
  EXPECT_THROW(m->update(b, 0), lagea::Error);
  auto no_goal = make_method("furl", ShapingConfig{}, kDims, 0);
  EXPECT_THROW(no_goal->update(w.batch(8, 0.5f, *no_goal), 0), lagea::Error);
  EXPECT_THROW(m->set_goal(torch::zeros({3}), w.instruction), lagea::Error);
  Episode short_frames = w.episode(10, false);
  short_frames.success.push_back(0);  // 11 flags for 10 frames
  EXPECT_THROW(m->on_episode_end(short_frames), lagea::Error);
}

TEST(LivProj, FrozenHeadsGiveTheSameRewardEveryUpdate) {
  World w;
  auto m = make("liv-proj", w);
  Batch b = w.batch(16, 0.5f, *m);
  EXPECT_TRUE(torch::equal(m->update(b, 0).reward, m->update(b, 1).reward));
}

TEST(Lagea, EpisodeEndGivesUnitMeanKeyFrameWeights) {
  World w;
  auto m = make("lagea", w);
  KeyFrames k = m->on_episode_end(w.episode(100, true));
  ASSERT_EQ(k.weights.size(), 100u);
  EXPECT_NEAR(std::accumulate(k.weights.begin(), k.weights.end(), 0.0) / 100, 1.0, 1e-5);
  EXPECT_EQ(k.indices.front(), 0);
  EXPECT_EQ(k.indices.back(), 99);
  EXPECT_GT(*std::max_element(k.weights.begin(), k.weights.end()), 1.5f);
  ShapingConfig uniform;
  uniform.key_frames.mode = "uniform";
  for (float x : make("lagea", w, uniform)->on_episode_end(w.episode(100, true)).weights) {
    EXPECT_EQ(x, 1.0f);
  }
}

TEST(Lagea, UpdateReportsFiniteRewardAndStatistics) {
  World w;
  auto m = make("lagea", w);
  UpdateResult r = m->update(w.batch(32, 0.3f, *m), 0);
  EXPECT_EQ(r.reward.size(0), 32);
  EXPECT_TRUE(torch::isfinite(r.reward).all().item<bool>());
  for (const char* key : {"loss_bce", "loss_nce", "loss_ranking", "r_goal", "r_fb", "alpha_fb",
                          "rho", "progress", "discrimination_gap"}) {
    EXPECT_TRUE(std::isfinite(r.stats.get(key))) << key;
  }
  EXPECT_FALSE(r.stats.reported("loss_sym"));            // before step 25,000
  EXPECT_THROW(r.stats.get("positives"), lagea::Error);  // furl's column, not lagea's
}

// The probe's terms: r_goal is the tanh of phi_delta / tau_goal, phi_delta the potential-based
// difference gamma phi(after) - phi(before) of the term named phi (phi after the action).
TEST(Lagea, TermsHoldGoalDeltaBeforeAndAfterItsTanh) {
  World w;
  ShapingConfig c;
  auto m = make("lagea", w, c);
  UpdateResult r = m->begin_update(w.batch(32, 0.3f, *m), 0);
  std::map<std::string, at::Tensor> terms(r.terms.begin(), r.terms.end());
  ASSERT_EQ(terms.count("phi_delta"), 1u);
  EXPECT_TRUE(torch::allclose(terms["r_goal"], torch::tanh(terms["phi_delta"] / c.reward.tau_goal),
                              1e-5, 1e-6));
  EXPECT_GT(terms["phi_delta"].abs().max().item<float>(), 0);
}

TEST(Lagea, SymmetricLossFromItsStartStepOnceASuccessExists) {
  World w;
  auto m = make("lagea", w);
  Batch b = w.batch(32, 0.3f, *m);
  m->on_episode_end(w.episode(50, false));
  EXPECT_FALSE(m->update(b, 30000).stats.reported("loss_sym"));  // no success yet
  m->on_episode_end(w.episode(50, true));
  EXPECT_FALSE(m->update(b, 24999).stats.reported("loss_sym"));
  EXPECT_TRUE(m->update(b, 25000).stats.reported("loss_sym"));
}

TEST(Lagea, FrozenHeadsAblationKeepsTheRewardFixed) {
  World w;
  ShapingConfig frozen;
  frozen.heads.train = false;
  auto m = make("lagea", w, frozen);
  Batch b = w.batch(32, 0.3f, *m);
  EXPECT_TRUE(torch::equal(m->update(b, 0).reward, m->update(b, 1).reward));
  EXPECT_FALSE(m->update(b, 2).stats.reported("loss_bce"));
  auto trained = make("lagea", w);
  EXPECT_FALSE(torch::equal(trained->update(b, 0).reward, trained->update(b, 1).reward));
}

TEST(Lagea, HeadsTrainOnEveryKthUpdate) {
  World w;
  ShapingConfig c;
  c.heads.every = 2;
  auto m = make("lagea", w, c);
  Batch b = w.batch(16, 0.5f, *m);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m->update(b, i).stats.reported("loss_bce"), i % 2 == 0);
  c.heads.every = 0;
  EXPECT_THROW(make_method("lagea", c, kDims, 0), lagea::Error);
}

TEST(Lagea, RhoAndDropSwitches) {
  World w;
  ShapingConfig fixed;
  fixed.rho.adaptive = false;
  auto m = make("lagea", w, fixed);
  EXPECT_NEAR(m->update(w.batch(32, 0.3f, *m), 0).stats.get("rho"), 0.25 * 0.5, 1e-12);
  ShapingConfig drop;
  drop.reward.drop = true;
  auto d = make("lagea", w, drop);
  Batch b = w.batch(32, 0.3f, *d);
  EXPECT_TRUE(torch::equal(d->update(b, 0).reward, b.r_task));
}

TEST(Lagea, AlignmentGrowsTheDiscriminationGap) {
  World w;
  ShapingConfig c;
  c.ranking.enabled = false;
  auto m = make("lagea", w, c);
  Batch probe = w.batch(128, 0.5f, *m);
  double before = gap(*m, probe);
  for (int i = 0; i < 300; ++i) m->update(w.batch(64, 0.5f, *m), i);
  double after = gap(*m, probe);
  EXPECT_GT(after, before + 1.0) << "before " << before << " after " << after;
}

TEST(Lagea, SaveAndLoadRestoreTheHeads) {
  World w;
  auto trained = make("lagea", w);
  for (int i = 0; i < 5; ++i) trained->update(w.batch(32, 0.5f, *trained), i);
  auto dir = std::filesystem::temp_directory_path();
  auto first = (dir / "shaping_heads_test_1.pt").string();
  auto second = (dir / "shaping_heads_test_2.pt").string();
  save(*trained, first);
  ShapingConfig frozen;
  frozen.heads.train = false;  // rewards then come from the loaded heads alone
  auto loaded = make("lagea", w, frozen), reloaded = make("lagea", w, frozen);
  auto untouched = make("lagea", w, frozen);  // same seed, so the trained heads' initial state
  load(*loaded, first);
  save(*loaded, second);
  load(*reloaded, second);
  Batch b = w.batch(16, 0.5f, *trained);
  at::Tensor r = loaded->update(b, 0).reward;
  EXPECT_TRUE(torch::equal(r, reloaded->update(b, 0).reward));
  EXPECT_FALSE(torch::equal(r, untouched->update(b, 0).reward));
  EXPECT_THROW(load(*loaded, first + ".missing"), lagea::Error);
  std::filesystem::remove(first);
  std::filesystem::remove(second);
}

// What a method returns for one round of episodes and updates, flattened for comparison.
struct Round {
  std::vector<Episode> episodes;
  std::vector<Batch> batches;
};

std::vector<float> play(Method& m, const Round& round) {
  std::vector<float> out;
  for (const auto& e : round.episodes) {
    if (m.relay()) {
      m.relay()->begin_episode();
      for (int t = 0; t < 200; t += 10) out.push_back(m.relay()->agent_at(t) == Agent::kMain);
    }
    auto w = m.on_episode_end(e).weights;
    out.insert(out.end(), w.begin(), w.end());
  }
  for (size_t i = 0; i < round.batches.size(); ++i) {
    at::Tensor r = m.update(round.batches[i], 30000 + int64_t(i)).reward.contiguous();
    out.insert(out.end(), r.data_ptr<float>(), r.data_ptr<float>() + r.numel());
  }
  return out;
}

Round make_round(World& w, const Method& m) {
  Round r;
  for (bool succeed : {false, true, false}) r.episodes.push_back(w.episode(40, succeed));
  for (int i = 0; i < 4; ++i) r.batches.push_back(w.batch(32, 0.3f, m));
  return r;
}

// Stop after one round, load the state into a fresh method, play the next round: the same
// numbers as the method that never stopped. A fresh method without the state differs, so the
// state (success EMA, stores, generators, relay position, heads) is what makes it exact.
TEST(MethodState, LoadedMethodContinuesExactly) {
  for (const char* name : {"lagea", "furl", "relay"}) {
    World w;
    ShapingConfig c;
    c.key_frames.mode = "random";  // draws from the key-frame generator
    c.ranking.sample = 16;
    auto straight = make(name, w, c);
    play(*straight, make_round(w, *straight));
    auto path = (std::filesystem::temp_directory_path() / "lagea_method_state.pt").string();
    save(*straight, path);
    auto resumed = make(name, w, c), fresh = make(name, w, c);
    load(*resumed, path);
    Round next = make_round(w, *straight);
    std::vector<float> expected = play(*straight, next);
    EXPECT_EQ(play(*resumed, next), expected) << name;
    EXPECT_NE(play(*fresh, next), expected) << name;
    EXPECT_THROW(load(*make("sac", w), path), lagea::Error) << name;  // another method's state
    std::filesystem::remove(path);
  }
}

TEST(Furl, GoalRankingTrainsBeforeTheFirstSuccessOnlyWithTheGoalImage) {
  World w;
  auto with_goal = make("furl", w), no_goal = make("furl-no-goal", w);
  Batch b = w.batch(32, 0.0f, *with_goal);
  EXPECT_TRUE(torch::equal(no_goal->update(b, 0).reward, no_goal->update(b, 1).reward));
  EXPECT_FALSE(torch::equal(with_goal->update(b, 0).reward, with_goal->update(b, 1).reward));
}

// Episode frames that walk from a start look through a waypoint look to the success look, each
// leg `leg` steps; success from step 2 * leg on.
struct Walk {
  at::Tensor start, waypoint;
  Episode episode(World& w, int steps, int leg) const {
    Episode e;
    at::Tensor t = torch::arange(steps, torch::kFloat).unsqueeze(1);
    at::Tensor first = (t / leg).clamp_max(1.0), second = ((t - leg) / leg).clamp(0.0, 1.0);
    at::Tensor look = (1 - first) * start + first * waypoint;
    e.frame_emb = (1 - second) * look + second * w.success_frame +
                  0.3 * torch::randn({steps, kDims.image}, w.gen);
    for (int i = 0; i < steps; ++i) e.success.push_back(i >= 2 * leg);
    return e;
  }
};

// FuRL stores the whole path to the first success and ranks each frame above the one 10 steps
// earlier, so the score rises along the path, also on its first leg, far from any success frame.
// (The earlier reading stored success frames only and left the first leg untaught.)
TEST(Furl, RankingTeachesTheScoreToRiseAlongThePathToSuccess) {
  World w;
  ShapingConfig c;
  c.ranking.sample = 64;  // keeps the test fast; the default is the SAC batch size
  auto m = make("furl-no-goal", w, c);
  Walk walk{torch::randn({kDims.image}, w.gen), torch::randn({kDims.image}, w.gen)};
  for (int e = 0; e < 4; ++e) m->on_episode_end(walk.episode(w, 60, 20));
  m->on_episode_end(w.episode(60, false));
  Episode probe = walk.episode(w, 20, 20);  // held out: the first leg only
  auto rise = [&](int64_t step) {           // mean score of its last 5 frames minus its first 5
    Batch b = w.batch(20, 0.0f, *m);
    b.frame_emb_after = probe.frame_emb;
    at::Tensor score = (m->update(b, step).reward - b.r_task) / c.vlm_scale;
    return score.slice(0, 15).mean().item<double>() - score.slice(0, 0, 5).mean().item<double>();
  };
  double before = rise(0);
  for (int i = 1; i < 300; ++i) rise(i);
  double after = rise(300);
  EXPECT_GT(after, 0.2);
  EXPECT_GT(after, before + 0.2);
}

// Relay stops on FuRL's positive count (the stored paths), not on the number of success frames.
TEST(Furl, RelayStopsWhenThePositiveStoreHoldsTheThreshold) {
  World w;
  ShapingConfig c;
  c.relay.stop_after_positive = 50;
  auto m = make("furl", w, c);
  Episode e = w.episode(60, false);
  e.success.assign(60, 0);
  e.success[29] = 1;  // one success frame; the positive path is frames 0..29
  m->on_episode_end(e);
  EXPECT_EQ(m->relay()->positives(), 30);
  EXPECT_TRUE(m->relay()->active());
  m->on_episode_end(e);
  EXPECT_EQ(m->relay()->positives(), 60);
  EXPECT_FALSE(m->relay()->active());
}

TEST(Lagea, RelayIsASwitchOnByDefault) {
  World w;
  auto relayed = make("lagea", w);
  ASSERT_NE(relayed->relay(), nullptr);
  EXPECT_EQ(relayed->update(w.batch(16, 0.3f, *relayed), 0).stats.get("relay_active"), 1.0);
  ShapingConfig c;
  c.relay.enabled = false;
  auto plain = make("lagea", w, c);
  EXPECT_EQ(plain->relay(), nullptr);
  EXPECT_LT(plain->columns().find("relay_active"), 0);
  EXPECT_NE(make("furl", w, c)->relay(), nullptr);  // furl relays whatever the switch says
}

// Rows without feedback all carry E_f(0); L_sym must not see them.
TEST(Lagea, SymmetricLossIgnoresRowsWithoutFeedback) {
  World w;
  auto with_only_feedback = make("lagea", w), with_extra_rows = make("lagea", w);
  Episode success = w.episode(50, true);
  for (auto* m : {&with_only_feedback, &with_extra_rows}) (*m)->on_episode_end(success);
  Batch b = w.batch(24, 0.5f, *with_only_feedback), extra = w.batch(8, 0.5f, *with_extra_rows);
  Batch both = b;
  for (auto [field, add] : {std::pair{&both.frame_emb_before, extra.frame_emb_before},
                            {&both.frame_emb_after, extra.frame_emb_after},
                            {&both.feedback_emb, torch::zeros_like(extra.feedback_emb)},
                            {&both.key_weight, extra.key_weight},
                            {&both.success, extra.success},
                            {&both.r_task, extra.r_task}}) {
    *field = torch::cat({*field, add});
  }
  both.has_feedback = torch::cat({torch::ones({24}), torch::zeros({8})});
  double alone = with_only_feedback->update(b, 30000).stats.get("loss_sym");
  EXPECT_NEAR(with_extra_rows->update(both, 30000).stats.get("loss_sym"), alone, 1e-5);
}

TEST(Lagea, ReportsTheShapingSignalStatistics) {
  World w;
  auto m = make("lagea", w);
  Stats s = m->update(w.batch(32, 0.3f, *m), 0).stats;
  for (const auto& [name, value] : named(SignalStats{})) {
    EXPECT_TRUE(std::isfinite(s.get(name))) << name;
  }
  EXPECT_GE(s.get("phi_saturated"), 0.0);
  EXPECT_LE(s.get("phi_saturated"), 1.0);
  EXPECT_GT(s.get("cos_goal_std"), 0.0);
}

TEST(EmbeddingStore, RingBufferKeepsTheNewestRows) {
  EmbeddingStore store(3);
  store.add(torch::arange(5, torch::kFloat).unsqueeze(1));  // rows 0..4: keeps 2, 3, 4
  EXPECT_EQ(store.size(), 3);
  Rng rng(0);
  at::Tensor s = store.sample(200, rng);
  EXPECT_GE(s.min().item<float>(), 2.0f);
  EXPECT_EQ(s.max().item<float>(), 4.0f);
  store.add(torch::full({1, 1}, 9.0f));  // overwrites the oldest (2)
  EXPECT_GE(store.sample(200, rng).min().item<float>(), 3.0f);
}

}  // namespace
}  // namespace lagea::shaping

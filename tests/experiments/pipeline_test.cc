// The pipeline's stages on a real Meta-World task with tiny settings: frames before/after each
// action, the feedback written into an episode's rows, what each key-frame mode does to the
// weights, the method's reward and statistics, and every method and ablation switch through the
// whole training loop.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "core/rng_streams.h"
#include "encoders/image_encoder.h"
#include "experiments/feedback_channel.h"
#include "experiments/frame_encoder.h"
#include "experiments/method_runner.h"
#include "experiments/stage_clock.h"
#include "experiments/trainer.h"
#include "learn/sac.h"
#include "net/test_server.h"
#include "run_columns.h"
#include "shaping/key_frames.h"
#include "shaping/methods.h"
#include "tasks/registry.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

const int kHorizon = tasks::family("metaworld").horizon;

// Tiny frames (16 px rendered, 8 px embedded: 192-D, the hash text width too, so liv's
// image-text cosine is defined), tiny networks and stores.
std::vector<std::string> tiny_sets() {
  return {"env.task=reach",
          "env.variant=fixed",
          "frames.size=16",
          "image_encoder.pixels.preprocess.size=8",
          "text_encoder.hash.dim=192",
          "sac.hidden=32",
          "sac.batch_size=32",
          "replay.capacity=4000",
          "train.warmup=300",
          "eval.every=100000",
          "train.checkpoint_every=100000",
          "shaping.heads.hidden=32",
          "shaping.heads.out=16",
          "shaping.ranking.store_capacity=2000",
          "shaping.ranking.sample=32"};
}

RunConfig tiny_config(const std::string& method, const std::vector<std::string>& extra = {}) {
  RunConfig c;
  std::vector<std::string> sets = tiny_sets();
  sets.push_back("train.method=" + method);
  sets.insert(sets.end(), extra.begin(), extra.end());
  configure(c, "", sets);
  return c;
}

// Removes every test's directory when the test program ends.
class TestDirs : public ::testing::Environment {
 public:
  static std::vector<fs::path>& all() {
    static std::vector<fs::path> dirs;
    return dirs;
  }
  void TearDown() override {
    for (const auto& dir : all()) fs::remove_all(dir);
  }
};
const auto* const kTestDirs = ::testing::AddGlobalTestEnvironment(new TestDirs);

fs::path test_dir(const std::string& suffix = "") {
  std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name() + suffix;
  for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  fs::path dir = fs::temp_directory_path() / ("lagea_pipeline_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  TestDirs::all().push_back(dir);
  return dir;
}

std::vector<nlohmann::json> read_jsonl(const fs::path& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// Drives the stages through one random-action episode by hand, as the training loop does. Its
// episodes' feedback lands in their rows at their own end (delivery.lag 0) unless asked.
class Driver {
 public:
  explicit Driver(RunConfig config, const fs::path& dir, int feedback_lag = 0)
      : config_(with_lag(std::move(config), feedback_lag)),
        env_(make_task_env(config_.env)),
        frames_(config_.frames, config_.image_encoder, *env_),
        method_(config_, *env_, &frames_),
        buffer_({env_->obs_dim(), env_->action_dim(), frames_.dim(),
                 method_.spec().inputs.feedback ? method_.text_dim() : 0},
                config_.replay.capacity),
        rng_(7) {
    if (!method_.spec().inputs.feedback) return;
    FeedbackChannelOptions o{config_.delivery,
                             config_.feedback,
                             config_.shaping.key_frames.mode == "vlm",
                             frames_.camera(),
                             frames_.dim(),
                             dir / "feedback.jsonl",
                             12};
    channel_.emplace(o, *env_, method_.method(), *method_.texts(), env_->instruction());
  }

  // Returns the episode's rows; the method has seen its end and its feedback (drained). Actions
  // are random, or the scripted expert's (a success).
  EpisodeRows episode(int64_t id, bool expert = false) {
    std::vector<float> obs = env_->reset(rng_.next_u64()).obs, action(env_->action_dim());
    frames_.reset(*env_);
    if (channel_) channel_->reset();
    EpisodeRows rows{id, 0, kHorizon};
    for (int t = 0; t < kHorizon; ++t) {
      for (float& a : action) a = static_cast<float>(rng_.uniform(-1, 1));
      if (expert) action = env_->expert_action();
      EnvStep s = env_->step(action);
      frames_.step(*env_, s.success);
      if (channel_) channel_->record(*env_, s.info);
      int64_t row = buffer_.add({.obs = obs,
                                 .action = action,
                                 .reward = s.reward,
                                 .next_obs = s.obs,
                                 .success = s.success,
                                 .episode = id,
                                 .step = t,
                                 .frame_before = frames_.before(),
                                 .frame_after = frames_.after()});
      if (t == 0) rows.first_row = row;
      obs = s.obs;
    }
    if (channel_) {
      channel_->end_episode(rows, frames_.episode(), buffer_);
      channel_->drain(DeliveryConfig{}.drain_timeout_s);
    } else {
      method_.method().on_episode_end(frames_.episode());
    }
    return rows;
  }

  std::vector<float> weights(const EpisodeRows& rows) const {
    std::vector<float> w;
    for (int t = 0; t < rows.length; ++t) w.push_back(buffer_.key_weight(rows.first_row + t));
    return w;
  }

  // One update's reward and statistics (the head training's included) on a sampled batch.
  std::vector<double> update(const learn::Batch& batch, int64_t step, std::vector<float>& reward) {
    std::vector<double> stats(method_.columns().size());
    method_.begin(batch, step, reward, stats);
    method_.finish(stats);
    return stats;
  }
  double stat(const std::vector<double>& stats, const std::string& name) const {
    auto it = std::ranges::find(method_.columns(), name);
    EXPECT_NE(it, method_.columns().end()) << name;
    return stats.at(it - method_.columns().begin());
  }

  FrameEncoder& frames() { return frames_; }
  MethodRunner& method() { return method_; }
  FeedbackChannel& channel() { return *channel_; }
  TrainEnv& env() { return *env_; }
  learn::ReplayBuffer& buffer() { return buffer_; }

 private:
  static RunConfig with_lag(RunConfig c, int lag) {
    c.delivery.lag = lag;
    return c;
  }

  RunConfig config_;
  std::unique_ptr<TrainEnv> env_;
  FrameEncoder frames_;
  MethodRunner method_;
  learn::ReplayBuffer buffer_;
  std::optional<FeedbackChannel> channel_;
  Rng rng_;
};

TEST(FrameEncoder, FrameBeforeIsThePreviousFrameAfter) {
  RunConfig config = tiny_config("liv");
  Driver d(config, test_dir());
  d.episode(0);
  // the after-frame of the last step is the embedding of what the default camera sees now
  EXPECT_EQ(d.frames().camera(), "corner2");
  auto encoder = encoders::make_image_encoder(config.image_encoder);
  auto expected = encoder->encode(d.env().render("corner2", 16, 16)).values;
  EXPECT_EQ(std::vector<float>(d.frames().after().begin(), d.frames().after().end()), expected);
  // sample every row many times and compare row t's before with row t-1's after
  learn::Batch batch(d.buffer().layout(), 4000);
  Rng rng(3);
  d.buffer().sample(rng, batch);
  int dim = d.frames().dim();
  std::map<int64_t, std::pair<std::vector<float>, std::vector<float>>> by_row;
  for (int i = 0; i < batch.size; ++i) {
    auto at = [&](const std::vector<float>& v) {
      return std::vector<float>(v.begin() + i * dim, v.begin() + (i + 1) * dim);
    };
    by_row[batch.rows[i]] = {at(batch.frame_before), at(batch.frame_after)};
  }
  int compared = 0, moved = 0;
  for (const auto& [row, frames] : by_row) {
    moved += frames.first != frames.second;
    auto previous = by_row.find(row - 1);
    if (previous == by_row.end()) continue;
    EXPECT_EQ(frames.first, previous->second.second) << "row " << row;
    ++compared;
  }
  EXPECT_GT(compared, 400);
  EXPECT_GT(moved, 10);  // the arm moves: not one frame copied into both
}

TEST(FeedbackChannel, FeedbackEmbeddingAndSaliencyWeightsReachTheEpisodesRows) {
  fs::path dir = test_dir();
  Driver d(tiny_config("lagea"), dir);
  EpisodeRows rows = d.episode(0);
  auto log = read_jsonl(dir / "feedback.jsonl");
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0]["episode"], 0);
  ASSERT_TRUE(log[0]["ok"].get<bool>()) << log[0].dump();
  EXPECT_TRUE(log[0].contains("reflection"));
  double norm = 0;
  for (float x : d.buffer().feedback(rows.first_row + 17)) norm += x * x;
  EXPECT_GT(norm, 0);
  std::vector<float> w = d.weights(rows);
  double mean = std::accumulate(w.begin(), w.end(), 0.0) / w.size();
  EXPECT_NEAR(mean, 1.0, 1e-4);
  EXPECT_GT(*std::max_element(w.begin(), w.end()), 2.0);  // peaks on key frames
  EXPECT_NEAR(w.front(), w.back(), 1e-6);                 // both endpoints are key frames
}

// With delivery.lag 1 an episode's feedback enters its rows when the next episode ends,
// whenever the reflection arrived: the same steps in every run.
TEST(FeedbackChannel, FeedbackEntersTheRowsOneEpisodeLater) {
  fs::path dir = test_dir();
  Driver d(tiny_config("lagea"), dir, /*feedback_lag=*/1);
  auto has_feedback = [&d](const EpisodeRows& rows) {
    auto f = d.buffer().feedback(rows.first_row + 17);
    return std::any_of(f.begin(), f.end(), [](float x) { return x != 0; });
  };
  EpisodeRows first = d.episode(0);
  EXPECT_EQ(read_jsonl(dir / "feedback.jsonl").size(), 1u);  // arrived and logged
  EXPECT_FALSE(has_feedback(first));                         // not applied yet
  EpisodeRows second = d.episode(1);
  EXPECT_TRUE(has_feedback(first));
  EXPECT_FALSE(has_feedback(second));
}

// A loopback VLM that answers every reflection of a failed reach episode after `delay_s`.
std::unique_ptr<net::TestServer> slow_vlm(double delay_s) {
  nlohmann::json reply = {
      {"task", "reach-v2"},
      {"outcome", "failure"},
      {"primary_error", {{"code", "drift_from_goal"}, {"explanation", "It drifted."}}},
      {"secondary_factors", nlohmann::json::array()},
      {"key_frame_indices", {10}},
      {"suggested_fix", "Go to the goal."},
      {"confidence", 0.5},
      {"summary", "The hand drifted away from the goal."}};
  return net::TestServer::sequence({{.body = net::chat_reply(reply.dump()), .delay_s = delay_s}});
}

// delivery.wait = false: a reflection not there when its rows are due is dropped for them and
// counted late, and the loop does not wait; wait = true waits for it.
TEST(FeedbackChannel, DeadlineModeDropsLateReflectionsWaitModeWaits) {
  auto server = slow_vlm(1.0);
  for (bool wait : {false, true}) {
    fs::path dir = test_dir(wait ? "wait" : "deadline");
    Driver d(tiny_config("lagea",
                         {"feedback.vlm=openai:" + server->url() + "/v1", "feedback.num_frames=4",
                          "delivery.vlm_frame_size=16", fmt::format("delivery.wait={}", wait)}),
             dir);
    EpisodeRows rows = d.episode(0);
    const FeedbackChannel::Counts& c = d.channel().totals();
    EXPECT_EQ(c.late, wait ? 0 : 1) << wait;
    EXPECT_EQ(c.delivered, wait ? 1 : 0) << wait;
    EXPECT_EQ(c.written, wait ? 1 : 0) << wait;
    auto f = d.buffer().feedback(rows.first_row + 17);
    EXPECT_EQ(std::any_of(f.begin(), f.end(), [](float x) { return x != 0; }), wait) << wait;
    EXPECT_EQ(read_jsonl(dir / "feedback.jsonl").size(), 1u) << wait;  // logged either way
  }
}

// A server whose every answer is unusable: each episode is counted failed, and once the failure
// share passes delivery.warn_failure_rate (after 10 due) one warning line says so.
TEST(FeedbackChannel, FailingServerIsCountedAndWarnedAboutOnce) {
  auto server = net::TestServer::sequence({{.body = net::chat_reply("not a reflection")}});
  Driver d(
      tiny_config("lagea", {"feedback.vlm=openai:" + server->url() + "/v1", "feedback.num_frames=4",
                            "delivery.vlm_frame_size=16", "feedback.max_attempts=1"}),
      test_dir());
  ::testing::internal::CaptureStderr();
  for (int e = 0; e < 12; ++e) d.episode(e);
  std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(d.channel().totals().failed, 12);
  EXPECT_EQ(d.channel().totals().written, 0);
  EXPECT_NE(err.find("lagea: warning: 10 of 10 reflections due gave no feedback"),
            std::string::npos)
      << err;
  EXPECT_EQ(std::ranges::count(err, '\n'), 1) << err;
}

TEST(FeedbackChannel, UniformKeyFramesGiveUnitWeights) {
  Driver d(tiny_config("lagea", {"shaping.key_frames.mode=uniform"}), test_dir());
  EpisodeRows rows = d.episode(0);
  for (float w : d.weights(rows)) ASSERT_FLOAT_EQ(w, 1.0f);
}

TEST(FeedbackChannel, EvenKeyFramesPeakAtEvenlySpacedSteps) {
  RunConfig config = tiny_config("lagea", {"shaping.key_frames.mode=even"});
  Driver d(config, test_dir());
  std::vector<float> w = d.weights(d.episode(0));
  float peak = *std::max_element(w.begin(), w.end());
  auto keys = shaping::even_key_frames(kHorizon, config.shaping.key_frames.max_frames);
  for (int k : keys) EXPECT_FLOAT_EQ(w[k], peak) << "step " << k;
  // far from every key frame the weight is the floor's share
  int far = (keys[0] + keys[1]) / 2;
  EXPECT_LT(w[far], 1.0f);
}

TEST(FeedbackChannel, VlmKeyFramesPeakWhereTheReflectionPoints) {
  fs::path dir = test_dir();
  Driver d(tiny_config("lagea", {"shaping.key_frames.mode=vlm"}), dir);
  std::vector<float> w = d.weights(d.episode(0));
  auto log = read_jsonl(dir / "feedback.jsonl");
  ASSERT_EQ(log.size(), 1u);
  auto indices = log[0]["reflection"]["key_frame_indices"].get<std::vector<int>>();
  ASSERT_FALSE(indices.empty());
  float peak = *std::max_element(w.begin(), w.end());
  for (int k : indices) EXPECT_FLOAT_EQ(w[k], peak) << "step " << k;
  int peaks = static_cast<int>(std::count(w.begin(), w.end(), peak));
  EXPECT_EQ(peaks, static_cast<int>(indices.size()));
}

TEST(MethodRunner, RewardIsFiniteAndStatsAreNamed) {
  Driver d(tiny_config("lagea"), test_dir());
  d.episode(0);
  learn::Batch batch(d.buffer().layout(), 32);
  Rng rng(5);
  d.buffer().sample(rng, batch);
  std::vector<float> reward(32);
  std::vector<double> stats = d.update(batch, 1000, reward);  // with the heads' own statistics
  for (float r : reward) EXPECT_TRUE(std::isfinite(r));
  for (const char* name :
       {"r_goal", "r_fb", "alpha_fb", "rho", "progress", "loss_bce", "loss_nce"}) {
    EXPECT_TRUE(std::isfinite(d.stat(stats, name))) << name;
  }
  std::vector<double> counts(FeedbackChannel::columns().size());
  d.channel().counts(counts);
  // submitted, dropped, delivered, failed, repaired, late, written
  EXPECT_EQ(counts, (std::vector<double>{1, 0, 1, 0, 0, 0, 1}));
}

TEST(MethodRunner, RestoredMethodRewardsAsTheSavedOne) {
  fs::path dir = test_dir();
  Driver a(tiny_config("lagea"), dir);
  a.episode(0);
  learn::ArchiveWriter out((dir / "stages.ckpt").string());
  a.method().save(out);
  a.channel().save(out);
  a.frames().save(out);
  out.commit();
  Driver b(tiny_config("lagea"), dir);
  learn::ArchiveReader in((dir / "stages.ckpt").string());
  b.method().restore(in);
  b.channel().restore(in);
  b.frames().restore(in);
  // the restored method trains and rewards exactly as the saved one
  learn::Batch batch(a.buffer().layout(), 32);
  Rng rng(5);
  a.buffer().sample(rng, batch);
  std::vector<float> ra(32), rb(32);
  auto comparable = [](std::vector<double> stats) {  // NaN: never reported
    for (double& x : stats) x = std::isnan(x) ? -1e300 : x;
    return stats;
  };
  EXPECT_EQ(comparable(a.update(batch, 1000, ra)), comparable(b.update(batch, 1000, rb)));
  EXPECT_EQ(ra, rb);
}

// L_sym through the stages on real episodes: absent before its start step, trained from it once
// an episode (the expert's) succeeded.
TEST(MethodRunner, SymmetricLossTrainsFromItsStartStepAfterASuccess) {
  RunConfig config = tiny_config("lagea", {"shaping.align.sym_start_step=2000"});
  Driver d(config, test_dir());
  d.episode(0);
  d.episode(1, /*expert=*/true);
  ASSERT_GT(d.buffer().size(), 0);
  learn::Batch batch(d.buffer().layout(), 32);
  Rng rng(3);
  std::vector<float> reward(32);
  d.buffer().sample(rng, batch);
  EXPECT_TRUE(std::isnan(d.stat(d.update(batch, 1999, reward), "loss_sym")));
  double sym = d.stat(d.update(batch, 2000, reward), "loss_sym");
  EXPECT_TRUE(std::isfinite(sym));
  EXPECT_GT(sym, 0.0);
}

// ------------------------------------------------------------------ the whole loop

struct LoopCase {
  std::string name;
  std::string method;
  std::vector<std::string> sets;
};

struct LoopRun {
  CsvTable metrics;
  std::vector<nlohmann::json> feedback;
  TrainResult result;

  std::vector<double> column(const std::string& name) const {
    std::vector<double> v;
    for (const auto& row : metrics.rows) v.push_back(row[metrics.column(name)]);
    return v;
  }
};

LoopRun run_loop(const LoopCase& c, int64_t steps) {
  TrainOptions o;
  o.config = tiny_config(c.method, c.sets);
  o.config.train.steps = steps;
  o.run_dir = test_dir();
  o.out = nullptr;
  fs::path dir = o.run_dir;
  TrainResult result = train(std::move(o));
  RunDir run{dir};
  for (const auto& f :
       {run.config(), run.metrics(), run.summary(), run.curves_png(), run.latest_checkpoint()}) {
    EXPECT_TRUE(fs::exists(f)) << f;
  }
  fs::path log = dir / "feedback.jsonl";
  return {read_csv(run.metrics()),
          fs::exists(log) ? read_jsonl(log) : std::vector<nlohmann::json>{}, result};
}

// Every episode (all have updates after the 300-step warm-up) has a finite critic loss and
// shaped-reward mean.
void expect_finite_training(const LoopRun& run, size_t episodes = 2) {
  const auto& header = run.metrics.header;
  EXPECT_EQ(std::set(header.begin(), header.end()).size(), header.size()) << "duplicate column";
  auto critic = run.column("critic_loss"), reward = run.column("reward_mean");
  ASSERT_EQ(critic.size(), episodes);
  for (size_t i = 0; i < critic.size(); ++i) {
    EXPECT_TRUE(std::isfinite(critic[i])) << "episode " << i;
    EXPECT_TRUE(std::isfinite(reward[i])) << "episode " << i;
  }
}

class EveryMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryMethod, TrainsThreeEpisodesWithFiniteLosses) {
  LoopRun run = run_loop({GetParam(), GetParam(), {}}, 3 * kHorizon);
  EXPECT_EQ(run.result.steps, 3 * kHorizon);
  expect_finite_training(run, 3);
  // relay methods (lagea by default) train a second, plain agent, which the checkpoint keeps
  bool relay = GetParam() == "relay" || GetParam().starts_with("furl") || GetParam() == "lagea";
  learn::ArchiveReader checkpoint(RunDir{run.result.run_dir}.latest_checkpoint().string());
  EXPECT_EQ(checkpoint.has("plain.sac"), relay);
  if (relay) EXPECT_EQ(run.column("relay_active").back(), 1.0);
  // the time breakdown of the last episode: the stages this method has took time, the others none
  bool frames = GetParam() != "sac";
  EXPECT_GT(run.column("time_physics_ms").back(), 0.0);
  EXPECT_GT(run.column("time_sac_ms").back(), 0.0);
  EXPECT_EQ(run.column("time_render_ms").back() > 0.0, frames);
  EXPECT_EQ(run.column("time_encode_ms").back() > 0.0, frames);
  EXPECT_EQ(run.column("time_plain_sac_ms").back() > 0.0, relay);  // train.overlap_plain
  if (GetParam() == "lagea") EXPECT_GT(run.column("time_heads_ms").back(), 0.0);
  std::map<std::string, double> session(run.result.ms_per_step.begin(),
                                        run.result.ms_per_step.end());
  EXPECT_EQ(session.size(), StageClock::columns().size());
  EXPECT_GT(session["sac"], 0.0);
  // the method's own columns, and no other method's
  EXPECT_EQ(std::ranges::count(run.metrics.header, "r_goal"), GetParam() == "lagea" ? 1 : 0);
  bool feedback = GetParam() == "lagea";
  EXPECT_EQ(run.feedback.size(), feedback ? 3u : 0u);  // drained at the closing checkpoint
  if (!feedback) return;
  // episodes 0 and 1's feedback entered their rows when episodes 1 and 2 ended (delivery.lag 1)
  EXPECT_EQ(run.column("fb_episodes_written").back(), 2);
  for (double l : run.column("loss_bce")) EXPECT_TRUE(std::isfinite(l));  // heads train
}

// Episode N's metrics.csv row counts the reflections as they stand when N ends: its own request
// and the deliveries due at its end (episode N - lag's), not the previous episode's counts;
// summary.json has the totals of the last row.
TEST(FeedbackCounts, EachRowCountsItsOwnEpisodeAndTheSummaryHasTheTotals) {
  for (int lag : {0, 1}) {
    SCOPED_TRACE(fmt::format("delivery.lag {}", lag));
    LoopRun run =
        run_loop({"counts", "lagea", {fmt::format("delivery.lag={}", lag)}}, 3 * kHorizon);
    std::vector<double> submitted = run.column("fb_submitted");
    std::vector<double> delivered = run.column("fb_delivered");
    std::vector<double> written = run.column("fb_episodes_written");
    ASSERT_EQ(submitted.size(), 3u);
    for (int n = 0; n < 3; ++n) {
      EXPECT_EQ(submitted[n], n + 1) << "episode " << n;
      EXPECT_EQ(delivered[n], std::max(0, n + 1 - lag)) << "episode " << n;
      EXPECT_EQ(written[n], delivered[n]) << "episode " << n;  // the critic never fails
    }
    auto summary = nlohmann::json::parse(read_file(RunDir{run.result.run_dir}.summary()));
    const auto& totals = summary.at("feedback");
    for (const auto& column : FeedbackChannel::columns()) {
      EXPECT_EQ(totals.at(column.substr(3)).get<double>(), run.column(column).back()) << column;
    }
  }
}

// A tiny-config run of `method` in `dir` to `steps` (continuing it when `resume`).
// `overlap` sets both second-thread switches (train.overlap_heads, train.overlap_plain).
TrainResult train_tiny(const std::string& method, const fs::path& dir, int64_t steps, bool resume,
                       bool overlap = true) {
  TrainOptions o;
  o.config = tiny_config(method);
  o.config.train.steps = steps;
  o.config.train.overlap_heads = overlap;
  o.config.train.overlap_plain = overlap;
  o.run_dir = dir;
  o.resume = resume;
  o.out = nullptr;
  return train(std::move(o));
}

// A run fed the built-in critic's reflections again through replay:RUN/feedback.jsonl trains
// exactly as the run that logged them; a log of another seed is refused naming both seeds.
TEST(ReplayBackend, ReplayedReflectionsTrainAsTheOriginalOnes) {
  auto run = [](const std::vector<std::string>& sets, const std::string& name) {
    TrainOptions o;
    o.config = tiny_config("lagea", sets);
    o.config.train.steps = 3 * kHorizon;
    o.run_dir = test_dir(name);
    o.out = nullptr;
    return RunDir{train(std::move(o)).run_dir};
  };
  RunDir original = run({}, "original");
  std::string replay = "feedback.vlm=replay:" + original.feedback().string();
  RunDir replayed = run({replay}, "replayed");
  EXPECT_EQ(deterministic_columns(replayed.metrics()), deterministic_columns(original.metrics()));
  EXPECT_EQ(deterministic_columns(replayed.eval()), deterministic_columns(original.eval()));
  auto lines = read_jsonl(replayed.feedback());
  ASSERT_EQ(lines.size(), 3u);
  for (const auto& line : lines) {
    EXPECT_TRUE(line["provenance"]["source"].get<std::string>().starts_with("replay of builtin"))
        << line.dump();
  }
  RunConfig c = tiny_config("lagea");
  int64_t seed = c.env.seed;
  try {
    configure(c, "", {fmt::format("env.seed={}", seed + 5), replay});
    ADD_FAILURE() << "a replay of another seed was accepted";
  } catch (const lagea::Error& e) {
    EXPECT_NE(std::string(e.what()).find(fmt::format("seed {}; this run", seed)), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(fmt::format("seed {} (a replay", seed + 5)),
              std::string::npos)
        << e.what();
  }
}

// The same seed and config write the same checkpoint bytes: no padding, addresses (torch's
// optimizer state keys), unfilled storage (a grown store's slice) or clock values in it.
class CheckpointBytes : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckpointBytes, TwoRunsOfOneSeedWriteIdenticalCheckpoints) {
  std::string checkpoint[2];
  for (int run = 0; run < 2; ++run) {
    TrainOptions o;
    o.config = tiny_config(GetParam(), {fmt::format("eval.every={}", kHorizon)});
    o.config.train.steps = 2 * kHorizon;
    o.run_dir = test_dir(std::to_string(run));
    o.out = nullptr;
    checkpoint[run] = read_file(RunDir{train(std::move(o)).run_dir}.latest_checkpoint());
  }
  ASSERT_EQ(checkpoint[0].size(), checkpoint[1].size());
  auto [a, b] = std::ranges::mismatch(checkpoint[0], checkpoint[1]);
  EXPECT_TRUE(a == checkpoint[0].end()) << "first difference at byte " << a - checkpoint[0].begin();
}

// A SAC agent of a run's latest checkpoint ("agent." the main one, "plain." relay RL's), as one
// vector.
std::vector<float> agent_parameters(const fs::path& dir, const std::string& prefix = "agent.") {
  RunConfig c = tiny_config("sac");
  const tasks::Family& mw = tasks::family("metaworld");
  learn::Sac sac(c.sac, mw.obs_dim, mw.action_dim, 0);
  sac.restore(learn::ArchiveReader(RunDir{dir}.latest_checkpoint().string()), prefix);
  return sac.parameters();
}

// Straight to 1300 steps vs stopped at 750 (mid-episode, after heads, stores and relay have
// state) and resumed: the same metrics, reflections and agent, for the shaping methods too.
class ResumeExactly : public ::testing::TestWithParam<std::string> {};

TEST_P(ResumeExactly, SplitRunMatchesTheStraightOne) {
  fs::path straight = test_dir("straight"), split = test_dir("split");
  train_tiny(GetParam(), straight, 1300, false);
  train_tiny(GetParam(), split, 750, false);
  EXPECT_EQ(train_tiny(GetParam(), split, 1300, true).resumed_from, 750);
  EXPECT_EQ(deterministic_columns(RunDir{straight}.metrics()),
            deterministic_columns(RunDir{split}.metrics()));
  EXPECT_EQ(agent_parameters(straight), agent_parameters(split));
  if (GetParam() == "lagea") {
    auto texts = [](const fs::path& dir) {
      std::vector<std::string> out;
      for (auto j : read_jsonl(dir / "feedback.jsonl")) {
        j["provenance"].erase("latency_s");  // wall-clock
        out.push_back(j.dump());
      }
      return out;
    };
    EXPECT_EQ(texts(straight), texts(split));
  }
}

// train.overlap_heads trains the heads, and train.overlap_plain the relay's plain agent, on a
// second thread during the SAC update: the run must be the one the sequential order gives,
// number for number.
class Overlapped : public ::testing::TestWithParam<std::string> {};

TEST_P(Overlapped, RunMatchesTheSequentialOne) {
  fs::path overlapped = test_dir("overlapped"), sequential = test_dir("sequential");
  train_tiny(GetParam(), overlapped, 1300, false, true);
  train_tiny(GetParam(), sequential, 1300, false, false);
  EXPECT_EQ(deterministic_columns(RunDir{overlapped}.metrics()),
            deterministic_columns(RunDir{sequential}.metrics()));
  EXPECT_EQ(agent_parameters(overlapped), agent_parameters(sequential));
  if (GetParam() != "lagea") {
    EXPECT_EQ(agent_parameters(overlapped, "plain."), agent_parameters(sequential, "plain."));
    EXPECT_NE(agent_parameters(overlapped, "plain."), agent_parameters(overlapped));
  }
  if (GetParam() == "relay") return;  // no heads
  // the heads did train (their loss reaches the log through the side thread)
  CsvTable t = read_csv(RunDir{overlapped}.metrics());
  auto column = std::ranges::find(t.header, GetParam() == "furl" ? "loss_ranking" : "loss_bce");
  ASSERT_NE(column, t.header.end());
  EXPECT_TRUE(std::isfinite(t.rows.back()[column - t.header.begin()]));
}

// Once relay has stopped for good (here before the first update: no positive frame needed), its
// plain agent never acts again and stops training: the checkpoint holds it as it was made, and
// it took no time. With relay on, it trains.
TEST(RelayStopped, ThePlainAgentNoLongerTrains) {
  RunConfig c = tiny_config("relay");
  const tasks::Family& mw = tasks::family("metaworld");
  learn::Sac fresh(c.sac, mw.obs_dim, mw.action_dim,
                   stream_seed(c.env.seed, RngStream::kPlainAgent));
  for (int stop_after : {0, 2500}) {
    SCOPED_TRACE(fmt::format("relay.stop_after_positive {}", stop_after));
    LoopRun run = run_loop(
        {"relay", "relay", {fmt::format("shaping.relay.stop_after_positive={}", stop_after)}},
        2 * kHorizon);
    bool stopped = stop_after == 0;
    EXPECT_EQ(run.column("relay_active").back(), stopped ? 0.0 : 1.0);
    EXPECT_EQ(agent_parameters(run.result.run_dir, "plain.") == fresh.parameters(), stopped);
    EXPECT_EQ(run.column("time_plain_sac_ms").back() == 0.0, stopped);
  }
}

// gtest names allow no '-': furl-no-goal -> furl_no_goal
std::string method_test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(Methods, CheckpointBytes, ::testing::Values("sac", "lagea"),
                         method_test_name);
INSTANTIATE_TEST_SUITE_P(Methods, ResumeExactly, ::testing::Values("relay", "furl", "lagea"),
                         method_test_name);
INSTANTIATE_TEST_SUITE_P(Methods, Overlapped, ::testing::Values("relay", "furl", "lagea"),
                         method_test_name);

// every method of the table but sac (the trainer tests run it), so a new method is tested here
std::vector<std::string> shaping_methods() {
  std::vector<std::string> names = shaping::method_names();
  std::erase(names, "sac");
  return names;
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod, ::testing::ValuesIn(shaping_methods()),
                         method_test_name);

// Every method trains on Fetch (50-step episodes, random goals): method i on Fetch task i mod 4,
// so the seven methods cover the four tasks; 12 episodes after a 100-step warm-up.
TEST(EveryMethodOnFetch, TrainsWithFiniteLossesAndFetchsSuccessTest) {
  const auto fetch = tasks::family("fetch").task_names();
  const auto methods = shaping::method_names();
  for (size_t i = 0; i < methods.size(); ++i) {
    const std::string& task = fetch[i % fetch.size()];
    SCOPED_TRACE(methods[i] + " on " + task);
    LoopRun run = run_loop({methods[i] + "_" + std::to_string(i),
                            methods[i],
                            {"env.task=" + task, "env.variant=random", "train.warmup=100",
                             "eval.every=300", "eval.episodes_random=2"}},
                           600);
    EXPECT_EQ(run.result.steps, 600);
    const auto critic = run.column("critic_loss");
    ASSERT_EQ(critic.size(), 12u);
    // the first two episodes are the warm-up (no updates, no loss yet)
    for (size_t e = 2; e < critic.size(); ++e) EXPECT_TRUE(std::isfinite(critic[e])) << e;
    const CsvTable eval = read_csv(RunDir{run.result.run_dir}.eval());
    ASSERT_EQ(eval.rows.size(), 2u);
    for (const auto& row : eval.rows) {
      const double success = row[eval.column("success")];
      EXPECT_TRUE(success == 0.0 || success == 0.5 || success == 1.0);  // of 2 episodes
    }
  }
}

TEST(Ablations, FixedRhoHoldsRhoAtItsValue) {
  LoopRun run = run_loop({"fixed_rho", "lagea", {"shaping.rho.adaptive=false"}}, 2 * kHorizon);
  expect_finite_training(run);
  for (double rho : run.column("rho")) EXPECT_NEAR(rho, 0.25 * 0.5, 1e-9);  // base * fixed
}

TEST(Ablations, DropShapingZeroesTheFusedTermButKeepsRho) {
  LoopRun run = run_loop({"drop", "lagea", {"shaping.reward.drop=true"}}, 2 * kHorizon);
  expect_finite_training(run);
  for (double r : run.column("r_tilde")) EXPECT_EQ(r, 0.0);
  for (double rho : run.column("rho")) EXPECT_GT(rho, 0.0);
}

TEST(Ablations, FrozenHeadsTrainNoAlignmentLoss) {
  LoopRun run = run_loop({"frozen", "lagea", {"shaping.heads.train=false"}}, 2 * kHorizon);
  expect_finite_training(run);
  // never reported (EveryMethod/lagea checks that training heads report it)
  for (double l : run.column("loss_bce")) EXPECT_TRUE(std::isnan(l));
}

TEST(Ablations, FreeFormFeedbackLogsFreeText) {
  LoopRun run = run_loop({"freeform", "lagea", {"feedback.mode=freeform"}}, 2 * kHorizon);
  expect_finite_training(run);
  ASSERT_EQ(run.feedback.size(), 2u);
  for (const auto& line : run.feedback) {
    EXPECT_FALSE(line.contains("reflection")) << line.dump();
    EXPECT_FALSE(line.value("free_text", "").empty()) << line.dump();
  }
}

TEST(Ablations, AbsoluteSimilaritiesChangeTheGoalTerm) {
  LoopRun delta = run_loop({"delta", "lagea", {}}, kHorizon);
  LoopRun absolute = run_loop({"absolute", "lagea", {"shaping.reward.absolute=true"}}, kHorizon);
  EXPECT_NE(delta.column("r_goal").back(), absolute.column("r_goal").back());
}

TEST(Ablations, RandomKeyFramesTrainToo) {
  LoopRun run = run_loop({"random", "lagea", {"shaping.key_frames.mode=random"}}, 2 * kHorizon);
  expect_finite_training(run);
}

}  // namespace
}  // namespace lagea::experiments

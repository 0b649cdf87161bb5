#include "experiments/method_hook.h"

#include <fmt/format.h>
#include <torch/torch.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <type_traits>

#include "core/error.h"
#include "encoders/embedding_cache.h"
#include "env/goal_image.h"
#include "experiments/side_thread.h"
#include "feedback/async_feedback.h"
#include "feedback/env_record.h"
#include "feedback/feedback_log.h"
#include "learn/sac.h"
#include "shaping/method.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

// Sub-streams of the run seed; the trainer uses 0..3.
constexpr uint64_t kMethodStream = 11, kFeedbackStream = 12;

// Columns of metrics.csv: the method's "shaping/<name>" statistics (the union over methods;
// "alpha", the feedback share, becomes alpha_fb), then the feedback worker's counts.
const std::vector<std::string> kShapingStats = {
    "reward_mean", "r_goal",   "r_fb",         "alpha",     "r_tilde",
    "rho",         "progress", "success_ema",  "vlm_score", "loss_bce",
    "loss_nce",    "loss_sym", "loss_ranking", "positives", "discrimination_gap",
    "relay_active"};
const std::vector<std::string> kFeedbackStats = {"fb_submitted", "fb_delivered", "fb_failed",
                                                 "fb_dropped", "fb_episodes_written"};

// A float32 tensor over `values` without a copy; the methods only read their batch.
at::Tensor view(const std::vector<float>& values, std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<float*>(values.data()), shape, torch::kFloat);
}

// Vectors of plain values as checkpoint records.
template <typename T>
void put_vector(learn::ArchiveWriter& out, const std::string& name, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.put(name, std::span(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)));
}
template <typename T>
std::vector<T> get_vector(const learn::ArchiveReader& in, const std::string& name) {
  std::vector<T> v(in.size(name) / sizeof(T));
  in.read_into(name, std::span(reinterpret_cast<char*>(v.data()), v.size() * sizeof(T)));
  return v;
}

// A private scratch file for the method's own torch archive (shaping saves to a path).
fs::path scratch_path(const void* owner) {
  return fs::temp_directory_path() / fmt::format("lagea_hook_{}_{}.pt", getpid(), owner);
}

// A finished episode whose reflection has not entered its rows yet.
struct Pending {
  int64_t first_row = 0;
  std::vector<float> weights;  // (T) key-frame weights; in vlm mode known only on delivery
  shaping::Episode episode;    // vlm mode: key frames wait for the VLM's indices
  // filled when the reflection arrives
  bool arrived = false;
  bool ok = false;                  // a usable reflection (or free text) to embed
  std::string text;                 // what gets embedded
  std::vector<int> vlm_key_frames;  // the steps the reflection cited
};

class MethodHook final : public ShapingHook {
 public:
  MethodHook(const RunConfig& c, const fs::path& run_dir)
      : config_(c.hook),
        key_frames_by_vlm_(c.shaping.key_frames.mode == "vlm"),
        vlm_frames_(c.feedback.vlm != "builtin"),
        log_path_(run_dir / "feedback.jsonl"),
        image_(encoders::make_image_encoder(c.image_encoder)),
        text_(encoders::make_text_encoder(c.text_encoder)),
        text_cache_(text_.get(), nullptr),
        torch_threads_(c.train.threads) {
    if (config_.feedback_lag < 0) {
      fail("config key 'hook.feedback_lag': {} must be >= 0", config_.feedback_lag);
    }
    auto seed = static_cast<uint64_t>(c.env.seed);
    shaping::Dims dims{image_->dim(), text_->dim(), text_->dim()};
    method_ = shaping::make_method(c.train.method, c.shaping, dims,
                                   Rng::derive(seed, kMethodStream).next_u64());
    env::Environment probe(c.env);
    instruction_ = probe.task().instruction;
    set_goal(c.env);
    if (!method_->needs_feedback()) return;
    const feedback::FeedbackConfig& fb = c.feedback;
    recorder_template_.emplace(probe, fb.num_frames);
    auto backend = feedback::make_backend(fb, Rng::derive(seed, kFeedbackStream).next_u64());
    async_ = std::make_unique<feedback::AsyncFeedback>(std::move(backend), fb);
  }

  const std::string& method() const override { return method_->name(); }
  int frame_dim() const override { return image_->dim(); }
  int feedback_dim() const override { return method_->needs_feedback() ? text_->dim() : 0; }
  std::vector<std::string> stat_names() const override { return method_stat_names(); }
  shaping::RelaySchedule* relay() override { return method_->relay(); }

  void on_reset(TrainEnv& env) override {
    last_frame_ = embed(environment(env), config_.frame_size).values;
    episode_frames_.clear();
    episode_success_.clear();
    episode_infos_.clear();
    if (recorder_template_) recorder_ = *recorder_template_;
    if (auto* relay = method_->relay()) relay->begin_episode();
  }

  void on_step(TrainEnv& env, const EnvStep& step, std::span<float> before,
               std::span<float> after) override {
    env::Environment& e = environment(env);
    encoders::Embeddings frame = embed(e, config_.frame_size);
    // the frame before this action is the one after the previous action (or the reset frame)
    std::copy(last_frame_.begin(), last_frame_.end(), before.begin());
    std::copy(frame.values.begin(), frame.values.end(), after.begin());
    last_frame_ = frame.values;
    episode_frames_.insert(episode_frames_.end(), frame.values.begin(), frame.values.end());
    episode_success_.push_back(step.success ? 1 : 0);
    if (recorder_) record(e, step.info);
  }

  void on_episode_end(const EpisodeRows& rows, learn::ReplayBuffer& buffer) override {
    join_side();
    auto steps = static_cast<int64_t>(episode_success_.size());
    LAGEA_CHECK(steps == rows.length);
    shaping::Episode episode{
        view(episode_frames_, {steps, image_->dim()}).clone(), episode_success_, {}};
    // methods without feedback have unit weights, which the rows already hold
    if (!method_->needs_feedback()) {
      method_->on_episode_end(episode);
      return;
    }
    Pending pending{rows.first_row, {}, {}};
    if (key_frames_by_vlm_) {
      pending.episode = std::move(episode);
    } else {
      pending.weights = method_->on_episode_end(episode).weights;
    }
    if (async_->submit(static_cast<uint64_t>(rows.episode), recorder_->take())) {
      pending_.emplace(rows.episode, std::move(pending));
      ++counts_.submitted;
    } else {
      ++counts_.dropped;
      if (key_frames_by_vlm_) method_->on_episode_end(pending.episode);  // saliency fallback
    }
    apply_through(rows.episode - config_.feedback_lag, buffer);
  }

  // Before a checkpoint: every submitted reflection arrives (and is logged); none is applied
  // early, so a resumed run applies them at the same episode ends as one that never stopped.
  void drain(learn::ReplayBuffer&) override {
    if (!async_) return;
    async_->wait_idle(config_.drain_timeout_s);
    collect();
  }

  void reward(const learn::Batch& batch, int64_t step, std::span<float> reward,
              std::span<double> stats) override {
    join_side();
    // in line: the whole update; overlapped: the reward now, the head training on side_
    shaping::Batch b = shaping_batch(batch);
    shaping::UpdateResult r =
        config_.overlap_heads ? method_->begin_update(b, step) : method_->update(b, step);
    at::Tensor out = r.reward.contiguous().to(torch::kFloat);
    LAGEA_CHECK(out.numel() == static_cast<int64_t>(reward.size()));
    std::copy(out.data_ptr<float>(), out.data_ptr<float>() + out.numel(), reward.begin());
    fill_stats(r.stats, stats);
    if (!r.train) return;
    if (!side_) {
      side_ = std::make_unique<SideThread>([n = torch_threads_] { learn::set_torch_threads(n); });
    }
    side_->run([this, train = std::move(r.train)] {
      side_stats_.clear();
      train(side_stats_);
    });
    side_running_ = true;
  }

  void after_update(std::span<double> stats) override {
    if (!side_running_) return;
    join_side();
    fill_stats(side_stats_, stats);
  }

  void save(learn::ArchiveWriter& out) const override {
    LAGEA_CHECK(!side_running_);  // the trainer saves between updates
    fs::path scratch = scratch_path(this);
    method_->save(scratch.string());
    if (fs::exists(scratch)) {
      std::ifstream f(scratch, std::ios::binary);
      std::string bytes{std::istreambuf_iterator<char>(f), {}};
      fs::remove(scratch);
      out.put("hook.method", bytes);
    }
    put_vector(out, "hook.last_frame", last_frame_);
    put_vector(out, "hook.episode_frames", episode_frames_);
    put_vector(out, "hook.episode_success", episode_success_);
    put_vector(out, "hook.episode_infos", episode_infos_);
    put_vector(out, "hook.last_stats", last_stats_);
    out.put_value("hook.episodes_written", episodes_written_);
    out.put_value("hook.feedback_counts", counts_);
    save_pending(out);
    int64_t log_bytes = fs::exists(log_path_) ? static_cast<int64_t>(fs::file_size(log_path_)) : 0;
    out.put_value("hook.log_bytes", log_bytes);
  }

  void restore(const learn::ArchiveReader& in) override {
    if (in.has("hook.method")) {
      fs::path scratch = scratch_path(this);
      std::string bytes = in.get("hook.method");
      std::ofstream(scratch, std::ios::binary).write(bytes.data(), std::ssize(bytes));
      method_->load(scratch.string());
      fs::remove(scratch);
    }
    last_frame_ = get_vector<float>(in, "hook.last_frame");
    episode_frames_ = get_vector<float>(in, "hook.episode_frames");
    episode_success_ = get_vector<uint8_t>(in, "hook.episode_success");
    episode_infos_ = get_vector<env::StepInfo>(in, "hook.episode_infos");
    last_stats_ = get_vector<double>(in, "hook.last_stats");
    episodes_written_ = in.get_value<int64_t>("hook.episodes_written");
    counts_ = in.get_value<feedback::FeedbackStats>("hook.feedback_counts");
    restore_pending(in);
    // reflections logged after the checkpoint belong to a future this run no longer has
    auto log_bytes = in.get_value<int64_t>("hook.log_bytes");
    if (fs::exists(log_path_) && static_cast<int64_t>(fs::file_size(log_path_)) > log_bytes) {
      fs::resize_file(log_path_, static_cast<uintmax_t>(log_bytes));
    }
    // the episode in progress: its privileged states again (frames for a VLM are not kept)
    if (recorder_template_) {
      recorder_ = *recorder_template_;
      for (const auto& info : episode_infos_) recorder_->add(info);
    }
  }

 private:
  static env::Environment& environment(TrainEnv& env) {
    env::Environment* e = env.environment();
    if (e == nullptr) fail("shaping methods need a Meta-World environment to render frames");
    return *e;
  }

  encoders::Embeddings embed(env::Environment& e, int size) {
    return image_->encode(e.render(config_.camera, size, size));
  }

  // Goal image from the run's own seed, rendered and embedded exactly as training frames.
  void set_goal(const env::EnvConfig& env_config) {
    env::GoalImage goal =
        env::goal_image(env_config, config_.camera, config_.frame_size, config_.frame_size);
    encoders::Embeddings g = image_->encode(goal.image);
    encoders::Embeddings t = text_cache_.text(std::span(&instruction_, 1));
    method_->set_goal(view(g.values, {g.dim}).clone(), view(t.values, {t.dim}).clone());
  }

  void record(env::Environment& e, const env::StepInfo& info) {
    episode_infos_.push_back(info);
    int t = recorder_->record().length();
    if (!vlm_frames_ || !recorder_->wants_frame(t)) {
      recorder_->add(info);
      return;
    }
    render::Image frame = e.render(config_.camera, config_.vlm_frame_size, config_.vlm_frame_size);
    recorder_->add(info, &frame);
  }

  // Logs every reflection that arrived and keeps its result with its pending episode.
  void collect() {
    for (const auto& d : async_->poll()) {
      if (!log_) log_ = std::make_unique<feedback::FeedbackLog>(log_path_.string());
      log_->write(d);
      auto it = pending_.find(static_cast<int64_t>(d.episode));
      if (it == pending_.end()) continue;
      Pending& p = it->second;
      p.arrived = true;
      p.ok = d.result.ok();
      if (p.ok) p.text = d.result.embedding_text(instruction_);
      if (d.result.reflection) p.vlm_key_frames = d.result.reflection->key_frame_indices;
    }
  }

  // Writes the feedback of every pending episode up to `last` into its rows, in episode order,
  // waiting for reflections still on their way (at most drain_timeout_s each).
  void apply_through(int64_t last, learn::ReplayBuffer& buffer) {
    while (!pending_.empty() && pending_.begin()->first <= last) {
      auto& [episode, p] = *pending_.begin();
      collect();
      if (!p.arrived && async_->wait_for(static_cast<uint64_t>(episode), config_.drain_timeout_s)) {
        collect();
      }
      apply(episode, p, buffer);  // never arrived: the rows keep zeros ("no feedback")
      pending_.erase(pending_.begin());
    }
  }

  void apply(int64_t episode, Pending& p, learn::ReplayBuffer& buffer) {
    if (key_frames_by_vlm_) {
      p.episode.vlm_key_frames = p.vlm_key_frames;
      p.weights = method_->on_episode_end(p.episode).weights;
    }
    ++counts_.delivered;
    if (!p.ok) {  // no feedback: the rows keep zeros and are skipped
      ++counts_.failed;
      return;
    }
    encoders::Embeddings e = text_cache_.text(std::span(&p.text, 1));
    buffer.write_feedback(episode, p.first_row, p.weights, e.row(0));
    ++episodes_written_;
  }

  // Episodes whose feedback is not in their rows yet, with what arrived for them.
  void save_pending(learn::ArchiveWriter& out) const {
    std::vector<int64_t> ids;
    for (const auto& [episode, p] : pending_) {
      ids.push_back(episode);
      std::string key = fmt::format("hook.pending.{}.", episode);
      out.put_value(key + "first_row", p.first_row);
      put_vector(out, key + "weights", p.weights);
      put_vector(out, key + "arrival", std::vector<uint8_t>{p.arrived, p.ok});
      out.put(key + "text", p.text);
      put_vector(out, key + "vlm_key_frames", p.vlm_key_frames);
      if (!key_frames_by_vlm_) continue;
      at::Tensor frames = p.episode.frame_emb.contiguous();
      put_vector(
          out, key + "frames",
          std::vector<float>(frames.data_ptr<float>(), frames.data_ptr<float>() + frames.numel()));
      put_vector(out, key + "success", p.episode.success);
    }
    put_vector(out, "hook.pending", ids);
  }

  void restore_pending(const learn::ArchiveReader& in) {
    pending_.clear();
    for (int64_t episode : get_vector<int64_t>(in, "hook.pending")) {
      std::string key = fmt::format("hook.pending.{}.", episode);
      Pending p;
      p.first_row = in.get_value<int64_t>(key + "first_row");
      p.weights = get_vector<float>(in, key + "weights");
      auto arrival = get_vector<uint8_t>(in, key + "arrival");
      p.arrived = true;  // one that had not arrived never will: this session did not submit it
      p.ok = arrival.at(0) && arrival.at(1);
      p.text = in.get(key + "text");
      p.vlm_key_frames = get_vector<int>(in, key + "vlm_key_frames");
      if (key_frames_by_vlm_) {
        auto frames = get_vector<float>(in, key + "frames");
        p.episode.success = get_vector<uint8_t>(in, key + "success");
        auto steps = static_cast<int64_t>(p.episode.success.size());
        p.episode.frame_emb = view(frames, {steps, image_->dim()}).clone();
      }
      pending_.emplace(episode, std::move(p));
    }
  }

  shaping::Batch shaping_batch(const learn::Batch& batch) const {
    int64_t n = batch.size;
    shaping::Batch b;
    b.frame_emb_before = view(batch.frame_before, {n, image_->dim()});
    b.frame_emb_after = view(batch.frame_after, {n, image_->dim()});
    b.success = view(batch.success, {n});
    b.r_task =
        torch::where(b.success > 0.5, method_->task_reward(true), method_->task_reward(false));
    if (method_->needs_feedback()) {
      b.feedback_emb = view(batch.feedback, {n, text_->dim()});
      b.key_weight = view(batch.key_weight, {n});
      // a row's feedback is all zeros until its episode's reflection arrived
      b.has_feedback = (b.feedback_emb.abs().sum(1) > 0).to(torch::kFloat);
    }
    return b;
  }

  // The side thread's head training ends before anything else touches the method.
  void join_side() {
    if (!side_running_) return;
    side_running_ = false;
    side_->wait();
  }

  // A statistic missing from this update keeps its last value (NaN if never reported).
  void fill_stats(const std::map<std::string, double>& reported, std::span<double> stats) {
    if (last_stats_.empty()) last_stats_.assign(kShapingStats.size(), NAN);
    // a method's statistic without a column would vanish silently: kShapingStats must list it
    constexpr std::string_view kPrefix = "shaping/";
    for (const auto& entry : reported) {
      const std::string& key = entry.first;
      LAGEA_CHECK(key.starts_with(kPrefix) &&
                  std::ranges::find(kShapingStats, key.substr(kPrefix.size())) !=
                      kShapingStats.end());
    }
    for (size_t i = 0; i < kShapingStats.size(); ++i) {
      auto it = reported.find(std::string(kPrefix) + kShapingStats[i]);
      if (it != reported.end()) last_stats_[i] = it->second;
      stats[i] = last_stats_[i];
    }
    std::span<double> fb = stats.subspan(kShapingStats.size());
    if (!async_) {
      std::fill(fb.begin(), fb.end(), NAN);
      return;
    }
    const feedback::FeedbackStats& s = counts_;
    std::array<double, 5> counts = {double(s.submitted), double(s.delivered), double(s.failed),
                                    double(s.dropped), double(episodes_written_)};
    std::copy(counts.begin(), counts.end(), fb.begin());
  }

  MethodHookConfig config_;
  bool key_frames_by_vlm_;  // shaping.key_frames.mode = vlm: weights wait for the reflection
  bool vlm_frames_;         // a VLM backend: sampled frames go into the episode record
  fs::path log_path_;       // RUN_DIR/feedback.jsonl, opened at the first delivery
  std::unique_ptr<encoders::ImageEncoder> image_;
  std::unique_ptr<encoders::TextEncoder> text_;
  encoders::EmbeddingCache text_cache_;  // instruction and repeated reflection texts
  std::unique_ptr<shaping::Method> method_;
  int torch_threads_;                 // train.threads, for the side thread too
  std::unique_ptr<SideThread> side_;  // head training during the SAC update (overlap_heads)
  shaping::Stats side_stats_;         // what the side thread's training reported
  bool side_running_ = false;         // between reward() and after_update()
  std::string instruction_;
  std::optional<feedback::EpisodeRecorder> recorder_template_, recorder_;
  std::vector<float> last_frame_;             // (Di) latest frame: the next step's before-frame
  std::vector<float> episode_frames_;         // (T x Di) frames after each action of the episode
  std::vector<uint8_t> episode_success_;      // (T)
  std::vector<env::StepInfo> episode_infos_;  // (T) privileged states, to rebuild on resume
  std::map<int64_t, Pending> pending_;        // episode id -> rows waiting for feedback
  std::unique_ptr<feedback::FeedbackLog> log_;
  int64_t episodes_written_ = 0;  // episodes whose rows got a feedback embedding
  // Episodes submitted or dropped, and reflections delivered into rows (failed: without
  // feedback), counted where the loop stands, not where the worker is: reproducible.
  feedback::FeedbackStats counts_;
  std::vector<double> last_stats_;                  // (kShapingStats) last reported values
  std::unique_ptr<feedback::AsyncFeedback> async_;  // last member: its workers stop first
};

}  // namespace

const std::vector<std::string>& method_stat_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all = kShapingStats;
    // SAC's temperature already owns the column "alpha"
    std::ranges::replace(all, std::string("alpha"), std::string("alpha_fb"));
    all.insert(all.end(), kFeedbackStats.begin(), kFeedbackStats.end());
    return all;
  }();
  return names;
}

std::unique_ptr<ShapingHook> make_method_hook(const RunConfig& config, const fs::path& run_dir) {
  return std::make_unique<MethodHook>(config, run_dir);
}

}  // namespace lagea::experiments

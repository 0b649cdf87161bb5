#include "shaping/method.h"

#include <fmt/ranges.h>
#include <torch/torch.h>

#include <algorithm>
#include <utility>

#include "core/error.h"
#include "shaping/method_base.h"
#include "shaping/state_archive.h"

namespace lagea::shaping {
namespace {

void check_shape(const at::Tensor& t, const char* field, std::vector<int64_t> shape) {
  if (!t.defined()) fail("shaping batch: '{}' is missing", field);
  if (t.sizes().vec() != shape) {
    fail("shaping batch: '{}' has shape {}, expected {}", field, fmt::join(t.sizes(), "x"),
         fmt::join(shape, "x"));
  }
}

}  // namespace

MethodBase::MethodBase(std::string name, const ShapingConfig& config, const Dims& dims,
                       uint64_t seed, bool relay)
    : name_(std::move(name)), config_(config), dims_(dims), seed_(seed) {
  if (relay) relay_.emplace(config.relay, Rng::derive(seed, kRelayStream).next_u64());
  if (config.heads.every < 1)
    fail("heads.every = {}: expected an integer >= 1", config.heads.every);
}

bool MethodBase::train_heads_now() {
  return config_.heads.train && updates_++ % config_.heads.every == 0;
}

void MethodBase::set_goal(const at::Tensor& goal_image, const at::Tensor& instruction) {
  check_shape(goal_image, "goal_image", {dims_.image});
  check_shape(instruction, "instruction", {dims_.text});
  goal_ = goal_image.to(torch::kFloat).detach();
  instruction_ = instruction.to(torch::kFloat).detach();
}

KeyFrames MethodBase::on_episode_end(const Episode& episode) {
  int hits = static_cast<int>(std::count(episode.success.begin(), episode.success.end(), 1));
  success_ema_ += config_.rho.ema_rate * ((hits > 0 ? 1.0 : 0.0) - success_ema_);
  seen_success_ = seen_success_ || hits > 0;
  if (relay_) relay_->end_episode(hits);
  return {{}, std::vector<float>(episode.success.size(), 1.0f)};
}

void MethodBase::check_episode(const Episode& episode) const {
  if (!goal_.defined()) fail("shaping method '{}': set_goal was not called", name_);
  check_shape(episode.frame_emb, "episode frame_emb",
              {static_cast<int64_t>(episode.success.size()), dims_.image});
}

void MethodBase::check_batch(const Batch& b, bool with_feedback) const {
  if (!b.r_task.defined()) fail("shaping batch: 'r_task' is missing");
  int64_t n = b.r_task.size(0);
  check_shape(b.r_task, "r_task", {n});
  check_shape(b.success, "success", {n});
  if (!needs_frames()) return;
  if (!goal_.defined()) fail("shaping method '{}': set_goal was not called", name_);
  check_shape(b.frame_emb_before, "frame_emb_before", {n, dims_.image});
  check_shape(b.frame_emb_after, "frame_emb_after", {n, dims_.image});
  if (!with_feedback) return;
  check_shape(b.feedback_emb, "feedback_emb", {n, dims_.feedback});
  check_shape(b.key_weight, "key_weight", {n});
  if (b.has_feedback.defined()) check_shape(b.has_feedback, "has_feedback", {n});
}

void MethodBase::save(const std::string& path) const {
  torch::serialize::OutputArchive archive;
  write_text(archive, "method", name_);
  write_number(archive, "success_ema", success_ema_);
  write_number(archive, "seen_success", seen_success_);
  write_number(archive, "updates", static_cast<double>(updates_));
  if (relay_) write_nested(archive, "relay", [this](auto& sub) { relay_->save(sub); });
  save_state(archive);
  archive.save_to(path);
}

void MethodBase::load(const std::string& path) {
  // a missing file, a foreign archive and a width mismatch all surface as c10::Error
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    if (std::string saved = read_text(archive, "method"); saved != name_) {
      fail("'{}' holds the state of method '{}', not '{}'", path, saved, name_);
    }
    success_ema_ = read_number(archive, "success_ema");
    seen_success_ = read_number(archive, "seen_success") != 0;
    updates_ = static_cast<int64_t>(read_number(archive, "updates"));
    if (relay_) read_nested(archive, "relay", [this](auto& sub) { relay_->load(sub); });
    load_state(archive);
  } catch (const c10::Error& e) {
    fail("cannot read the state of method '{}' from '{}': {}", name_, path,
         e.what_without_backtrace());
  }
}

UpdateResult MethodBase::fuzzy_reward(const Batch& batch, const at::Tensor& score) const {
  UpdateResult out;
  out.reward = (batch.r_task + config_.vlm_scale * score).detach();
  out.stats["shaping/vlm_score"] = score.mean().item<double>();
  out.stats["shaping/reward_mean"] = out.reward.mean().item<double>();
  out.stats["shaping/success_ema"] = success_ema_;
  if (relay_) out.stats["shaping/relay_active"] = relay_->active() ? 1.0 : 0.0;
  return out;
}

namespace {

// Plain SAC: the sparse task reward only.
class Sac : public MethodBase {
 public:
  Sac(const ShapingConfig& c, const Dims& d, uint64_t seed)
      : MethodBase("sac", c, d, seed, false) {}
  bool needs_frames() const override { return false; }
  UpdateResult begin_update(const Batch& batch, int64_t) override {
    check_batch(batch, false);
    return {batch.r_task.detach().clone(),
            {{"shaping/reward_mean", batch.r_task.mean().item<double>()}}};
  }
};

// LIV (and Relay = LIV + relay RL): cosine of the raw encoder image and instruction embeddings.
class Liv : public MethodBase {
 public:
  Liv(const std::string& name, const ShapingConfig& c, const Dims& d, uint64_t seed, bool relay)
      : MethodBase(name, c, d, seed, relay) {
    if (d.image != d.text) {
      fail("method '{}' needs image and text embeddings of one width, got {} and {}", name, d.image,
           d.text);
    }
  }
  UpdateResult begin_update(const Batch& batch, int64_t) override {
    check_batch(batch, false);
    torch::NoGradGuard no_grad;
    at::Tensor score =
        torch::cosine_similarity(batch.frame_emb_after, instruction_.unsqueeze(0), 1);
    return fuzzy_reward(batch, score);
  }
};

// LIV-Proj: LIV through randomly initialised projection heads that are never trained.
class LivProj : public MethodBase {
 public:
  LivProj(const ShapingConfig& c, const Dims& d, uint64_t seed)
      : MethodBase("liv-proj", c, d, seed, false),
        heads_(d, c.heads, Rng::derive(seed, kHeadStream).next_u64()) {}
  UpdateResult begin_update(const Batch& batch, int64_t) override {
    check_batch(batch, false);
    torch::NoGradGuard no_grad;
    at::Tensor score = heads_.image(batch.frame_emb_after).matmul(heads_.text(instruction_));
    return fuzzy_reward(batch, score);
  }

 private:
  ProjectionHeads heads_;
};

}  // namespace

UpdateResult Method::update(const Batch& batch, int64_t step) {
  UpdateResult result = begin_update(batch, step);
  if (result.train) std::exchange(result.train, {})(result.stats);
  return result;
}

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names = {"sac",  "liv",          "liv-proj", "relay",
                                                 "furl", "furl-no-goal", "lagea"};
  return names;
}

std::unique_ptr<Method> make_method(const std::string& name, const ShapingConfig& config,
                                    const Dims& dims, uint64_t seed) {
  if (name == "sac") return std::make_unique<Sac>(config, dims, seed);
  if (name == "liv") return std::make_unique<Liv>(name, config, dims, seed, false);
  if (name == "relay") return std::make_unique<Liv>(name, config, dims, seed, true);
  if (name == "liv-proj") return std::make_unique<LivProj>(config, dims, seed);
  if (name == "furl") return make_furl(config, dims, seed, true);
  if (name == "furl-no-goal") return make_furl(config, dims, seed, false);
  if (name == "lagea") return make_lagea(config, dims, seed);
  fail("unknown method '{}' (expected one of: {})", name, fmt::join(method_names(), ", "));
}

}  // namespace lagea::shaping

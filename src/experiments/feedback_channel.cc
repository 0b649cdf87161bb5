#include "experiments/feedback_channel.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <chrono>

#include "core/error.h"
#include "experiments/run_dir.h"
#include "experiments/stop_signals.h"

namespace lagea::experiments {

FeedbackChannel::FeedbackChannel(const FeedbackChannelOptions& o, const TrainEnv& env,
                                 shaping::Method& method, encoders::EmbeddingCache& texts,
                                 std::string instruction)
    : delivery_(o.delivery),
      key_frames_by_vlm_(o.key_frames_by_vlm),
      vlm_frames_(feedback::backend_sees_frames(o.feedback.vlm)),
      camera_(o.camera),
      log_path_(o.log_path),
      method_(method),
      texts_(texts),
      instruction_(std::move(instruction)),
      frame_dim_(o.frame_dim),
      empty_record_(env.episode_recorder(o.feedback.num_frames)),
      recorder_(empty_record_) {
  auto backend = feedback::make_backend(o.feedback, o.seed);
  async_ = std::make_unique<feedback::AsyncFeedback>(std::move(backend), o.feedback);
}

const std::vector<std::string>& FeedbackChannel::columns() {
  static const std::vector<std::string> names = {
      "fb_submitted", "fb_dropped", "fb_delivered",       "fb_failed",
      "fb_repaired",  "fb_late",    "fb_episodes_written"};
  return names;
}

namespace {

std::array<int64_t, 7> in_column_order(const FeedbackChannel::Counts& c) {
  return {c.submitted, c.dropped, c.delivered, c.failed, c.repaired, c.late, c.written};
}

// A step's privileged state as numbers, for the checkpoint: StepInfo's padding would be
// whatever the stack held.
constexpr size_t kInfoNumbers = 17;
static_assert(sizeof(env::StepInfo) == 128, "a new StepInfo field needs a place in to_numbers");

std::vector<double> to_numbers(const std::vector<env::StepInfo>& infos) {
  std::vector<double> out;
  out.reserve(infos.size() * kInfoNumbers);
  for (const auto& i : infos) {
    out.push_back(i.success);
    for (const auto* v : {&i.hand, &i.tcp, &i.object, &i.goal})
      out.insert(out.end(), v->begin(), v->end());
    out.insert(out.end(), {i.finger_opening, double(i.num_contacts), double(i.object_grasped),
                           double(i.elapsed_steps)});
  }
  return out;
}

std::vector<env::StepInfo> from_numbers(const std::vector<double>& numbers) {
  if (numbers.size() % kInfoNumbers != 0)
    fail("checkpoint record 'feedback.episode_infos' is malformed");
  std::vector<env::StepInfo> out(numbers.size() / kInfoNumbers);
  const double* x = numbers.data();
  for (auto& i : out) {
    i.success = *x++ != 0;
    for (auto* v : {&i.hand, &i.tcp, &i.object, &i.goal}) {
      std::copy_n(x, 3, v->begin());
      x += 3;
    }
    i.finger_opening = *x++;
    i.num_contacts = static_cast<int>(*x++);
    i.object_grasped = *x++ != 0;
    i.elapsed_steps = static_cast<int>(*x++);
  }
  return out;
}

}  // namespace

void FeedbackChannel::counts(std::span<double> out) const {
  std::ranges::transform(in_column_order(counts_), out.begin(),
                         [](int64_t n) { return double(n); });
}

std::vector<std::pair<std::string, int64_t>> FeedbackChannel::named_totals() const {
  std::vector<std::pair<std::string, int64_t>> out;
  auto values = in_column_order(counts_);
  for (size_t i = 0; i < values.size(); ++i) out.emplace_back(columns()[i].substr(3), values[i]);
  return out;
}

void FeedbackChannel::reset() {
  recorder_ = empty_record_;
  episode_infos_.clear();
}

void FeedbackChannel::record(TrainEnv& env, const env::StepInfo& info) {
  episode_infos_.push_back(info);
  int t = recorder_.record().length();
  if (!vlm_frames_ || !recorder_.wants_frame(t)) {
    recorder_.add(info);
    return;
  }
  int side = delivery_.vlm_frame_size;
  render::Image frame = env.render(camera_, side, side);
  recorder_.add(info, &frame);
}

shaping::KeyFrames FeedbackChannel::end_episode(const EpisodeRows& rows, shaping::Episode episode,
                                                learn::ReplayBuffer& buffer) {
  Pending pending{rows.first_row, {}, {}};
  shaping::KeyFrames keys;
  if (key_frames_by_vlm_) {
    pending.episode = std::move(episode);
  } else {
    keys = method_.on_episode_end(episode);
    pending.weights = keys.weights;
  }
  if (async_->submit(static_cast<uint64_t>(rows.episode), recorder_.take())) {
    pending_.emplace(rows.episode, std::move(pending));
    ++counts_.submitted;
  } else {
    ++counts_.dropped;
    if (key_frames_by_vlm_) method_.on_episode_end(pending.episode);  // saliency fallback
  }
  apply_through(rows.episode - delivery_.lag, buffer);
  warn_if_failing();
  return keys;
}

void FeedbackChannel::warn_if_failing() {
  const Counts& c = counts_;
  int64_t due = c.delivered + c.late;
  if (warned_ || due < 10) return;
  double rate = double(c.failed + c.late) / double(due);
  if (rate < delivery_.warn_failure_rate) return;
  warned_ = true;
  fmt::print(stderr,
             "lagea: warning: {} of {} reflections due gave no feedback ({} failed, {} late, {} "
             "repaired); see feedback.jsonl\n",
             c.failed + c.late, due, c.failed, c.late, c.repaired);
}

namespace {

// Waits for `ready(slice_s)` up to `timeout_s` in short slices, cut short by a stop request
// (Ctrl-C must not wait out a hung server; the stop's own wait is delivery.stop_drain_s).
template <class Ready>
bool wait_unless_stopped(double timeout_s, Ready ready) {
  using Clock = std::chrono::steady_clock;
  constexpr double kSlice_s = 0.2;
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const double left = std::chrono::duration<double>(end - Clock::now()).count();
    if (ready(std::clamp(left, 0.0, kSlice_s))) return true;
    if (left <= kSlice_s || StopSignals::requested()) return false;
  }
}

}  // namespace

void FeedbackChannel::drain(double timeout_s, bool stopping) {
  if (stopping) {
    async_->wait_idle(timeout_s);
  } else {
    wait_unless_stopped(timeout_s, [&](double s) { return async_->wait_idle(s); });
  }
  collect();
}

// Logs every reflection that arrived and keeps its result with its pending episode.
void FeedbackChannel::collect() {
  for (const auto& d : async_->poll()) {
    if (!log_) log_ = std::make_unique<feedback::FeedbackLog>(log_path_.string());
    log_->write(d);
    ++log_lines_;
    auto it = pending_.find(static_cast<int64_t>(d.episode));
    if (it == pending_.end()) continue;
    Pending& p = it->second;
    p.arrived = true;
    p.ok = d.result.ok();
    p.repaired = d.result.provenance.repaired;
    if (p.ok) p.text = d.result.embedding_text(instruction_);
    if (d.result.reflection) p.vlm_key_frames = d.result.reflection->key_frame_indices;
  }
}

// Writes the feedback of every pending episode up to `last` into its rows, in episode order; in
// wait mode it waits for reflections still on their way (at most drain_timeout_s each).
void FeedbackChannel::apply_through(int64_t last, learn::ReplayBuffer& buffer) {
  while (!pending_.empty() && pending_.begin()->first <= last) {
    auto& [episode, p] = *pending_.begin();
    collect();
    const auto arrived = [&](double s) { return async_->wait_for(uint64_t(episode), s); };
    if (!p.arrived && delivery_.wait && wait_unless_stopped(delivery_.drain_timeout_s, arrived)) {
      collect();
    }
    apply(episode, p, buffer);
    pending_.erase(pending_.begin());
  }
}

void FeedbackChannel::apply(int64_t episode, Pending& p, learn::ReplayBuffer& buffer) {
  if (key_frames_by_vlm_) {
    p.episode.vlm_key_frames = p.vlm_key_frames;  // none when late: the saliency fallback
    p.weights = method_.on_episode_end(p.episode).weights;
  }
  if (!p.arrived) {  // late: the rows keep zeros ("no feedback"); its log line comes later
    ++counts_.late;
    return;
  }
  ++counts_.delivered;
  counts_.repaired += p.repaired ? 1 : 0;
  if (!p.ok) {  // no feedback: the rows keep zeros and are skipped
    ++counts_.failed;
    return;
  }
  encoders::Embeddings e = texts_.text(std::span(&p.text, 1));
  buffer.write_feedback(episode, p.first_row, p.weights, e.row(0));
  ++counts_.written;
}

void FeedbackChannel::save(learn::ArchiveWriter& out) const {
  out.put_vector("feedback.episode_infos", to_numbers(episode_infos_));
  out.put_value("feedback.counts", counts_);
  save_pending(out);
  out.put_value("feedback.log_lines", log_lines_);
}

void FeedbackChannel::restore(const learn::ArchiveReader& in) {
  episode_infos_ = from_numbers(in.get_vector<double>("feedback.episode_infos"));
  counts_ = in.get_value<Counts>("feedback.counts");
  restore_pending(in);
  // reflections logged after the checkpoint belong to a future this run no longer has
  log_lines_ = in.get_value<int64_t>("feedback.log_lines");
  cut_to_lines(log_path_, log_lines_);
  // the episode in progress: its privileged states again (frames for a VLM are not kept)
  recorder_ = empty_record_;
  for (const auto& info : episode_infos_) recorder_.add(info);
}

// Episodes whose feedback is not in their rows yet, with what arrived for them.
void FeedbackChannel::save_pending(learn::ArchiveWriter& out) const {
  std::vector<int64_t> ids;
  for (const auto& [episode, p] : pending_) {
    ids.push_back(episode);
    std::string key = fmt::format("feedback.pending.{}.", episode);
    out.put_value(key + "first_row", p.first_row);
    out.put_vector(key + "weights", p.weights);
    out.put_vector(key + "arrival", std::vector<uint8_t>{p.arrived, p.ok, p.repaired});
    out.put(key + "text", p.text);
    out.put_vector(key + "vlm_key_frames", p.vlm_key_frames);
    if (!key_frames_by_vlm_) continue;
    at::Tensor frames = p.episode.frame_emb.contiguous();
    out.put_vector(key + "frames", std::vector<float>(frames.data_ptr<float>(),
                                                      frames.data_ptr<float>() + frames.numel()));
    out.put_vector(key + "success", p.episode.success);
  }
  out.put_vector("feedback.pending", ids);
}

void FeedbackChannel::restore_pending(const learn::ArchiveReader& in) {
  pending_.clear();
  for (int64_t episode : in.get_vector<int64_t>("feedback.pending")) {
    std::string key = fmt::format("feedback.pending.{}.", episode);
    Pending p;
    p.first_row = in.get_value<int64_t>(key + "first_row");
    p.weights = in.get_vector<float>(key + "weights");
    auto arrival = in.get_vector<uint8_t>(key + "arrival");
    p.arrived = true;  // one that had not arrived never will: this session did not submit it
    p.ok = arrival.at(0) && arrival.at(1);
    p.repaired = arrival.at(0) && arrival.at(2);
    p.text = in.get(key + "text");
    p.vlm_key_frames = in.get_vector<int>(key + "vlm_key_frames");
    if (key_frames_by_vlm_) {
      auto frames = in.get_vector<float>(key + "frames");
      p.episode.success = in.get_vector<uint8_t>(key + "success");
      auto steps = static_cast<int64_t>(p.episode.success.size());
      p.episode.frame_emb =
          torch::from_blob(frames.data(), {steps, frame_dim_}, torch::kFloat).clone();
    }
    pending_.emplace(episode, std::move(p));
  }
}

}  // namespace lagea::experiments

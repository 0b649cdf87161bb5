#include "learn/replay_buffer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "core/allocator.h"
#include "core/error.h"

namespace lagea::learn {
namespace {

// Episode ids and steps are stored as float32, exact below 2^24.
constexpr int64_t kMaxExactInt = int64_t{1} << 24;

void copy_or_zero(float* dst, std::span<const float> src, int width) {
  if (src.empty()) {
    std::fill(dst, dst + width, 0.0f);
    return;
  }
  LAGEA_CHECK(static_cast<int>(src.size()) == width);
  std::memcpy(dst, src.data(), sizeof(float) * width);
}

struct SaveHeader {
  ReplayLayout layout;
  int64_t capacity, next, size;
};

}  // namespace

namespace {

// Batch::Batch checks before its members allocate.
int checked_batch_size(const ReplayLayout& l, int n) {
  double floats = 2.0 * l.obs_dim + l.action_dim + 2.0 * l.frame_dim + l.feedback_dim + 8;
  check_fits_in_memory(static_cast<double>(n) * floats * sizeof(float),
                       fmt::format("sac.batch_size = {}", n));
  return n;
}

}  // namespace

Batch::Batch(const ReplayLayout& l, int n)
    : size(checked_batch_size(l, n)),
      rows(n),
      obs(size_t(n) * l.obs_dim),
      action(size_t(n) * l.action_dim),
      reward(n),
      next_obs(size_t(n) * l.obs_dim),
      terminated(n),
      success(n),
      key_weight(n),
      episode(n),
      step(n),
      frame_before(size_t(n) * l.frame_dim),
      frame_after(size_t(n) * l.frame_dim),
      feedback(size_t(n) * l.feedback_dim) {}

ReplayBuffer::ReplayBuffer(const ReplayLayout& layout, int64_t capacity)
    : layout_(layout), capacity_(capacity) {
  if (capacity < 1) fail("replay.capacity = {} must be at least 1", capacity);
  int w = 0;
  auto column = [&w](int width) {
    int offset = w;
    w += width;
    return offset;
  };
  obs_ = column(layout.obs_dim);
  action_ = column(layout.action_dim);
  reward_ = column(1);
  next_obs_ = column(layout.obs_dim);
  terminated_ = column(1);
  success_ = column(1);
  key_weight_ = column(1);
  episode_ = column(1);
  step_ = column(1);
  frame_before_ = column(layout.frame_dim);
  frame_after_ = column(layout.frame_dim);
  feedback_ = column(layout.feedback_dim);
  width_ = w;
  check_fits_in_memory(static_cast<double>(capacity) * width_ * sizeof(float),
                       fmt::format("replay.capacity = {} ({} floats per row)", capacity, width_));
  // default-initialised on purpose: untouched pages cost no resident memory
  data_.reset(new float[static_cast<size_t>(capacity) * width_]);
}

int64_t ReplayBuffer::add(const Transition& t) {
  LAGEA_CHECK(t.episode >= 0 && t.episode < kMaxExactInt && t.step >= 0 && t.step < kMaxExactInt);
  int64_t row = next_;
  float* r = at(row);
  copy_or_zero(r + obs_, t.obs, layout_.obs_dim);
  copy_or_zero(r + action_, t.action, layout_.action_dim);
  r[reward_] = t.reward;
  copy_or_zero(r + next_obs_, t.next_obs, layout_.obs_dim);
  r[terminated_] = t.terminated ? 1.0f : 0.0f;
  r[success_] = t.success ? 1.0f : 0.0f;
  r[key_weight_] = 1.0f;
  r[episode_] = static_cast<float>(t.episode);
  r[step_] = static_cast<float>(t.step);
  copy_or_zero(r + frame_before_, t.frame_before, layout_.frame_dim);
  copy_or_zero(r + frame_after_, t.frame_after, layout_.frame_dim);
  std::fill(r + feedback_, r + feedback_ + layout_.feedback_dim, 0.0f);
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  return row;
}

void ReplayBuffer::sample(Rng& rng, Batch& b) const {
  LAGEA_CHECK(size_ > 0);
  for (int i = 0; i < b.size; ++i) copy_row(rng.integer(0, size_ - 1), i, b);
}

void ReplayBuffer::gather(std::span<const int64_t> rows, Batch& b) const {
  LAGEA_CHECK(static_cast<int64_t>(rows.size()) == b.size);
  for (int i = 0; i < b.size; ++i) {
    LAGEA_CHECK(rows[i] >= 0 && rows[i] < size_);
    copy_row(rows[i], i, b);
  }
}

void ReplayBuffer::copy_row(int64_t row, int i, Batch& b) const {
  auto copy = [](std::vector<float>& dst, int i, const float* src, int width) {
    if (width > 0) std::memcpy(dst.data() + size_t(i) * width, src, sizeof(float) * width);
  };
  const float* r = at(row);
  b.rows[i] = row;
  copy(b.obs, i, r + obs_, layout_.obs_dim);
  copy(b.action, i, r + action_, layout_.action_dim);
  b.reward[i] = r[reward_];
  copy(b.next_obs, i, r + next_obs_, layout_.obs_dim);
  b.terminated[i] = r[terminated_];
  b.success[i] = r[success_];
  b.key_weight[i] = r[key_weight_];
  b.episode[i] = r[episode_];
  b.step[i] = r[step_];
  copy(b.frame_before, i, r + frame_before_, layout_.frame_dim);
  copy(b.frame_after, i, r + frame_after_, layout_.frame_dim);
  copy(b.feedback, i, r + feedback_, layout_.feedback_dim);
}

int64_t ReplayBuffer::write_feedback(int64_t episode, int64_t first_row,
                                     std::span<const float> weights,
                                     std::span<const float> feedback) {
  LAGEA_CHECK(first_row >= 0 && first_row < capacity_);
  LAGEA_CHECK(feedback.empty() || static_cast<int>(feedback.size()) == layout_.feedback_dim);
  int64_t written = 0;
  for (size_t i = 0; i < weights.size(); ++i) {
    int64_t row = (first_row + static_cast<int64_t>(i)) % capacity_;
    float* r = at(row);
    // a row past size_ was never written; a row with another id was overwritten since
    if (row >= size_ || r[episode_] != static_cast<float>(episode) ||
        r[step_] != static_cast<float>(i)) {
      continue;
    }
    r[key_weight_] = weights[i];
    if (!feedback.empty())
      std::memcpy(r + feedback_, feedback.data(), sizeof(float) * feedback.size());
    ++written;
  }
  return written;
}

void ReplayBuffer::save(ArchiveWriter& out) const {
  out.put_value("replay.header", SaveHeader{layout_, capacity_, next_, size_});
  size_t bytes = sizeof(float) * static_cast<size_t>(size_) * width_;
  out.put("replay.rows", std::span(reinterpret_cast<const char*>(data_.get()), bytes));
}

void ReplayBuffer::restore(const ArchiveReader& in) {
  auto h = in.get_value<SaveHeader>("replay.header");
  if (!(h.layout == layout_) || h.capacity != capacity_) {
    fail(
        "checkpoint replay buffer has capacity {} and row layout obs {} action {} frame {} "
        "feedback {}; this run expects capacity {} and obs {} action {} frame {} feedback {}",
        h.capacity, h.layout.obs_dim, h.layout.action_dim, h.layout.frame_dim,
        h.layout.feedback_dim, capacity_, layout_.obs_dim, layout_.action_dim, layout_.frame_dim,
        layout_.feedback_dim);
  }
  if (h.size < 0 || h.size > capacity_ || h.next < 0 || h.next >= capacity_) {
    fail("checkpoint replay buffer is inconsistent (size {}, next {})", h.size, h.next);
  }
  size_t bytes = sizeof(float) * static_cast<size_t>(h.size) * width_;
  in.read_into("replay.rows", std::span(reinterpret_cast<char*>(data_.get()), bytes));
  next_ = h.next;
  size_ = h.size;
}

}  // namespace lagea::learn

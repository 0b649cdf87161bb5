// Replay buffer: a ring of transitions in one float32 allocation sized once at construction.
// Each row holds the transition and the extras reward shaping attaches to it (frame embeddings
// before/after the action, the episode's feedback embedding, the key-frame weight), so sampling
// a batch is one contiguous copy per row and no step allocates.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "core/rng.h"
#include "learn/archive.h"

namespace lagea::learn {

struct ReplayConfig {
  int64_t capacity = 500'000;

  template <class V>
  void visit(V& v) {
    v("capacity", capacity, "transitions kept before the oldest is overwritten (reference code)",
      at_least(1));
  }
};

// Widths of a row's fields; the extras are 0 for methods that do not use them.
struct ReplayLayout {
  int obs_dim = 0;
  int action_dim = 0;
  int frame_dim = 0;     // image embedding of the frame before and after the action (e.g. 1024)
  int feedback_dim = 0;  // feedback text embedding shared by an episode's rows (e.g. 768)

  bool operator==(const ReplayLayout&) const = default;
};

// One transition as the training loop hands it over; empty extras are stored as zeros.
struct Transition {
  std::span<const float> obs;           // (obs_dim)
  std::span<const float> action;        // (action_dim)
  float reward = 0;                     // env reward (sparse: success - 1, or the dense oracle)
  std::span<const float> next_obs;      // (obs_dim)
  bool terminated = false;              // true terminal: no bootstrap (truncation keeps bootstrap)
  bool success = false;                 // the task's success test after the action
  int64_t episode = 0;                  // episode id, counted from 0 over the run
  int step = 0;                         // step index within the episode
  std::span<const float> frame_before;  // (frame_dim) or empty
  std::span<const float> frame_after;   // (frame_dim) or empty
};

// A sampled batch; every array is preallocated once, row-major (size x width).
struct Batch {
  int size = 0;
  std::vector<int64_t> rows;        // (size) buffer row of each sample
  std::vector<float> obs;           // (size x obs_dim)
  std::vector<float> action;        // (size x action_dim)
  std::vector<float> reward;        // (size)
  std::vector<float> next_obs;      // (size x obs_dim)
  std::vector<float> terminated;    // (size) 1 = no bootstrap
  std::vector<float> success;       // (size) 1 = success after the action
  std::vector<float> key_weight;    // (size) key-frame weight, 1 until feedback arrives
  std::vector<float> episode;       // (size) episode id
  std::vector<float> step;          // (size) step within the episode
  std::vector<float> frame_before;  // (size x frame_dim)
  std::vector<float> frame_after;   // (size x frame_dim)
  std::vector<float> feedback;      // (size x feedback_dim), zeros until feedback arrives

  Batch(const ReplayLayout& layout, int size);
};

class ReplayBuffer {
 public:
  ReplayBuffer(const ReplayLayout& layout, int64_t capacity);

  // Stores one transition (overwriting the oldest when full) and returns its row.
  int64_t add(const Transition& t);
  // Uniform sample with replacement; needs size() > 0.
  void sample(Rng& rng, Batch& batch) const;
  // The given rows (batch.size of them, each < size()) in order, e.g. one episode's.
  void gather(std::span<const int64_t> rows, Batch& batch) const;

  // Writes an episode's feedback embedding and per-step key-frame weights into its rows, which
  // start at `first_row` and follow in ring order. Rows since overwritten by a newer episode are
  // skipped; returns how many rows were written.
  int64_t write_feedback(int64_t episode, int64_t first_row, std::span<const float> weights,
                         std::span<const float> feedback);

  int64_t size() const { return size_; }
  int64_t capacity() const { return capacity_; }
  const ReplayLayout& layout() const { return layout_; }
  int row_width() const { return width_; }
  // Read-only view of one stored row's fields (for tests and shaping).
  std::span<const float> obs(int64_t row) const { return field(row, obs_, layout_.obs_dim); }
  std::span<const float> feedback(int64_t row) const {
    return field(row, feedback_, layout_.feedback_dim);
  }
  float key_weight(int64_t row) const { return at(row)[key_weight_]; }
  int64_t episode(int64_t row) const { return static_cast<int64_t>(at(row)[episode_]); }

  // Exact contents (only the filled rows) as checkpoint records, streamed without a copy;
  // restore() throws lagea::Error when they do not match this buffer's layout and capacity.
  void save(ArchiveWriter& out) const;
  void restore(const ArchiveReader& in);

 private:
  void copy_row(int64_t row, int i, Batch& batch) const;  // into the batch's i-th sample
  const float* at(int64_t row) const { return data_.get() + row * width_; }
  float* at(int64_t row) { return data_.get() + row * width_; }
  std::span<const float> field(int64_t row, int offset, int width) const {
    return {at(row) + offset, static_cast<size_t>(width)};
  }

  ReplayLayout layout_;
  int64_t capacity_;
  // column offsets inside a row
  int obs_, action_, reward_, next_obs_, terminated_, success_, key_weight_, episode_, step_,
      frame_before_, frame_after_, feedback_, width_;
  // (capacity x width_); pages are touched only when rows are written, so resident memory grows
  // with the fill level rather than being paid up front.
  std::unique_ptr<float[]> data_;
  int64_t next_ = 0;
  int64_t size_ = 0;
};

}  // namespace lagea::learn

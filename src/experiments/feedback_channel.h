// The pipeline's feedback stage (methods whose table entry asks for feedback): each episode is
// recorded step by step, sent to the asynchronous reflection worker when it ends, every
// reflection is logged to RUN_DIR/feedback.jsonl, and its text embedding enters the episode's
// replay rows with the method's key-frame weights when the episode `delivery.lag` episodes later
// ends: a fixed point, so runs are reproducible under any VLM latency.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "encoders/embedding_cache.h"
#include "experiments/train_env.h"
#include "feedback/async_feedback.h"
#include "feedback/feedback_log.h"
#include "learn/archive.h"
#include "learn/replay_buffer.h"
#include "shaping/method.h"

namespace lagea::experiments {

struct DeliveryConfig {
  int lag = 1;
  bool wait = true;
  double drain_timeout_s = 120.0;
  double stop_drain_s = 5.0;
  int vlm_frame_size = 256;
  double warn_failure_rate = 0.5;

  template <class V>
  void visit(V& v) {
    v("lag", lag,
      "an episode's reflection enters its rows when the episode this many later ends (waiting "
      "for a late VLM): a fixed point keeps runs reproducible; 1 leaves the VLM an episode",
      at_least(0));
    v("wait", wait,
      "true: a reflection not ready when its rows are due is waited for (drain_timeout_s): "
      "reproducible under any latency; false: it is dropped for those rows (counted fb_late) "
      "and the loop goes on: bounded cost, numbers depend on the server's speed");
    v("drain_timeout_s", drain_timeout_s,
      "longest wait for a reflection, before a checkpoint or when its rows are due", at_least(0));
    v("stop_drain_s", stop_drain_s,
      "longest wait for reflections in flight when a stop signal ends the run; later ones are "
      "abandoned (their episodes keep no feedback): Ctrl-C must not wait for a hung server",
      at_least(0));
    v("vlm_frame_size", vlm_frame_size, "side of frames sent to a VLM backend (reference: 256)",
      within(8, 4096));
    v("warn_failure_rate", warn_failure_rate,
      "warn once on stderr when this share of the episodes due (after 10) got no feedback",
      within(0, 1));
  }
};

// A finished episode's place in the replay buffer.
struct EpisodeRows {
  int64_t episode = 0;    // id, counted from 0 over the run
  int64_t first_row = 0;  // buffer row of step 0; later steps follow in ring order
  int length = 0;
};

struct FeedbackChannelOptions {
  const DeliveryConfig& delivery;
  const feedback::FeedbackConfig& feedback;
  bool key_frames_by_vlm;  // shaping.key_frames.mode = vlm: weights wait for the reflection
  std::string camera;      // frames for a VLM backend
  int frame_dim;           // width of the frame embeddings in an Episode
  std::filesystem::path log_path;
  uint64_t seed;  // the backend's generator
};

class FeedbackChannel {
 public:
  // `method` gives the key-frame weights; `texts` embeds reflections. Both outlive the channel.
  FeedbackChannel(const FeedbackChannelOptions& options, const TrainEnv& env,
                  shaping::Method& method, encoders::EmbeddingCache& texts,
                  std::string instruction);

  // Where the episodes stand, counted where the loop stands (not where the worker is), so the
  // counts are reproducible in wait mode.
  struct Counts {
    int64_t submitted = 0;  // sent to the worker
    int64_t dropped = 0;    // refused by a full queue
    int64_t delivered = 0;  // reflections that arrived by the time their rows were due
    int64_t failed = 0;     // of those, without feedback
    int64_t repaired = 0;   // of those, with a contradicted outcome replaced (on_contradiction)
    int64_t late = 0;       // not arrived when due: the rows stay without feedback
    int64_t written = 0;    // episodes whose rows got a feedback embedding
  };

  // The metrics.csv columns counts() fills, in Counts order: each episode's row holds the counts
  // as they stand when it ends (its own request and the deliveries it was due included).
  static const std::vector<std::string>& columns();
  void counts(std::span<double> out) const;
  // The same counts named by their columns without "fb_", for summary.json.
  std::vector<std::pair<std::string, int64_t>> named_totals() const;
  const Counts& totals() const { return counts_; }

  // Whether record() renders frames from the environment (a VLM backend) or reads only the
  // privileged state (the built-in critic).
  bool renders_frames() const { return vlm_frames_; }
  void reset();  // an episode starts
  // After every env step: its privileged state (and for a VLM, at sampled steps, a frame).
  void record(TrainEnv& env, const env::StepInfo& info);
  // The episode ended: the method's key frames (now, or on delivery in vlm mode), the reflection
  // requested, and every reflection now due written into its episode's rows. Returns the key
  // frames (none in vlm mode, where they wait for the reflection).
  shaping::KeyFrames end_episode(const EpisodeRows& rows, shaping::Episode episode,
                                 learn::ReplayBuffer& buffer);
  // Before a checkpoint: every submitted reflection arrives and is logged; none is applied early,
  // so a resumed run applies them at the same episode ends as one that never stopped.
  // Waits for the reflections in flight, at most `timeout_s`, and logs them; a stop request cuts
  // the wait short unless `stopping` (the stop's own wait, delivery.stop_drain_s).
  void drain(double timeout_s, bool stopping = false);

  void save(learn::ArchiveWriter& out) const;
  void restore(const learn::ArchiveReader& in);

 private:
  // A finished episode whose reflection has not entered its rows yet.
  struct Pending {
    int64_t first_row = 0;
    std::vector<float> weights;  // (T) key-frame weights; in vlm mode known only on delivery
    shaping::Episode episode;    // vlm mode: key frames wait for the VLM's indices
    bool arrived = false;
    bool ok = false;                  // a usable reflection (or free text) to embed
    bool repaired = false;            // its outcome was replaced by the observed one
    std::string text;                 // what gets embedded
    std::vector<int> vlm_key_frames;  // the steps the reflection cited
  };

  void collect();
  void apply_through(int64_t last, learn::ReplayBuffer& buffer);
  void apply(int64_t episode, Pending& p, learn::ReplayBuffer& buffer);
  void warn_if_failing();
  void save_pending(learn::ArchiveWriter& out) const;
  void restore_pending(const learn::ArchiveReader& in);

  DeliveryConfig delivery_;
  bool key_frames_by_vlm_;
  bool vlm_frames_;  // a VLM backend: sampled frames go into the episode record
  std::string camera_;
  std::filesystem::path log_path_;  // opened at the first delivery
  shaping::Method& method_;
  encoders::EmbeddingCache& texts_;
  std::string instruction_;
  int frame_dim_;
  feedback::EpisodeRecorder empty_record_, recorder_;
  std::vector<env::StepInfo> episode_infos_;  // (T) privileged states, to rebuild on resume
  std::map<int64_t, Pending> pending_;        // episode id -> rows waiting for feedback
  std::unique_ptr<feedback::FeedbackLog> log_;
  int64_t log_lines_ = 0;  // feedback.jsonl's lines, which a resume cuts it back to
  Counts counts_;
  bool warned_ = false;                             // the failure-rate warning was given
  std::unique_ptr<feedback::AsyncFeedback> async_;  // last member: its workers stop first
};

}  // namespace lagea::experiments

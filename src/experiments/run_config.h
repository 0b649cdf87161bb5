// Everything a training run is configured by, one struct per component; `lagea train` builds it
// from defaults, then --config FILE.toml, then --set key=value, and writes it to
// RUN_DIR/config.toml.
#pragma once

#include <string>
#include <vector>

#include "core/bounds.h"
#include "encoders/image_encoder.h"
#include "encoders/text_encoder.h"
#include "env/environment.h"
#include "experiments/episode_card.h"
#include "experiments/feedback_channel.h"
#include "experiments/frame_encoder.h"
#include "feedback/config.h"
#include "learn/replay_buffer.h"
#include "learn/sac.h"
#include "shaping/config.h"
#include "shaping/methods.h"

namespace lagea::experiments {

// The run seed is env.seed: the fixed variant's configuration and every stream derive from it.
struct TrainConfig {
  std::string method = "sac";
  std::string label;
  int64_t steps = 1'000'000;
  int64_t warmup = 10'000;
  int updates_per_step = 1;
  int threads = 1;
  bool overlap_plain = true;
  bool overlap_heads = true;
  int64_t checkpoint_every = 50'000;

  template <class V>
  void visit(V& v) {
    v.choice("method", method, shaping::method_names(),
             "reward method (`lagea train --help` describes each); sac = sparse task reward only");
    v("label", label,
      "what reports and plots call this run's method, e.g. an experiment arm's name "
      "(lagea-linear-delta), so that it is not pooled with the method's own runs; empty: the "
      "method's name");
    v("steps", steps, "env steps in total (paper: 1M)", within(1, 1e10));
    v("warmup", warmup, "uniform random actions before the first update (reference: 10k)",
      at_least(0));
    v("updates_per_step", updates_per_step,
      "gradient updates per env step after warm-up (reference)", within(1, 1000));
    v("threads", threads, "libtorch threads; 1 leaves the other core to the simulator",
      within(1, 256));
    v("overlap_plain", overlap_plain,
      "relay RL: update the plain agent on a second thread while the main agent updates (the "
      "same numbers, on the core the simulator leaves idle during updates)");
    v("overlap_heads", overlap_heads,
      "train the method's projection heads on a second thread while SAC updates: the same "
      "numbers, on the core the simulator leaves idle during updates");
    v("checkpoint_every", checkpoint_every, "env steps between checkpoints, plus one at the end",
      at_least(1));
  }
};

// The name reports and plots give the run's method: its label, or the method's name.
inline const std::string& method_label(const TrainConfig& train) {
  return train.label.empty() ? train.method : train.label;
}

struct EvalConfig {
  int64_t every = 10'000;
  int episodes_random = 10;
  int episodes_fixed = 1;

  template <class V>
  void visit(V& v) {
    v("every", every, "env steps between evaluations (reference: 10k)", at_least(1));
    v("episodes_random", episodes_random,
      "episodes per evaluation on random-goal tasks (reference)", at_least(1));
    v("episodes_fixed", episodes_fixed,
      "episodes per evaluation on fixed-goal tasks (deterministic)", at_least(1));
  }
};

struct RunConfig {
  TrainConfig train;
  EvalConfig eval;
  env::EnvConfig env;
  learn::SacConfig sac;
  learn::ReplayConfig replay;
  // the shaping methods (unused by sac): frames, encoders, feedback and the method's numbers
  FrameConfig frames;
  DeliveryConfig delivery;
  encoders::ImageEncoderConfig image_encoder;
  encoders::TextEncoderConfig text_encoder;
  feedback::FeedbackConfig feedback;
  shaping::ShapingConfig shaping;
  CardConfig cards;  // episode cards (episode_card.h)

  template <class V>
  void visit(V& v) {
    v.section("train", train);
    v.section("eval", eval);
    v.section("env", env);
    v.section("sac", sac);
    v.section("replay", replay);
    v.section("frames", frames);
    v.section("delivery", delivery);
    v.section("image_encoder", image_encoder);
    v.section("text_encoder", text_encoder);
    v.section("feedback", feedback);
    v.section("shaping", shaping);
    v.section("cards", cards);
    // keys of earlier versions, so an old config file or script gets a pointer, not a dead end
    v.renamed("hook.camera", "frames.camera");
    v.renamed("hook.frame_size", "frames.size");
    v.renamed("hook.vlm_frame_size", "delivery.vlm_frame_size");
    v.renamed("hook.drain_timeout_s", "delivery.drain_timeout_s");
    v.renamed("hook.feedback_lag", "delivery.lag");
    v.renamed("hook.overlap_heads", "train.overlap_heads");
    v.renamed("feedback.deadline_s", "feedback.budget_s");
  }
};

// Applies a TOML file (if `file` is not empty) then each key=value, then validate(); all or
// nothing: on an error `config` is unchanged. Throws lagea::Error naming the key and value.
void configure(RunConfig& config, const std::string& file, const std::vector<std::string>& sets);
// Every component's ranges and the combinations no single field can check alone.
void validate(const RunConfig& config);
// The effective configuration as TOML (with a one-line reason per key).
std::string to_toml(RunConfig config);

}  // namespace lagea::experiments

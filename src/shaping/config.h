// Every number of LaGEA's shaping and of the baselines, with its default and why (docs/shaping.md).
// Defaults follow the paper; where it is silent, the reference code (shared/reference/method.md).
#pragma once

#include <cstdint>
#include <string>

#include "core/bounds.h"

namespace lagea::shaping {

// Key frames and per-step weights (paper "Key Frame Generation").
struct KeyFrameConfig {
  std::string mode = "saliency";
  std::string space = "raw";
  int max_frames = 16;
  int half_window = 2;
  float floor = 0.25f;
  float w_s = 0.5f;
  float w_v = 0.3f;
  float w_a = 0.2f;

  template <class V>
  void visit(V& v) {
    v.choice("mode", mode, {"saliency", "uniform", "random", "even", "vlm"},
             "saliency: paper; uniform: all weights 1; random/even: ablations; vlm: VLM's indices");
    v.choice("space", space, {"raw", "projected"},
             "raw: cos of encoder embeddings (paper eq.); projected: E_i space (Algorithm 1)");
    v("max_frames", max_frames, "M, key frames per episode (reference)", at_least(1));
    v("half_window", half_window, "h, triangular kernel half-width in steps (reference)",
      at_least(0));
    v("floor", floor, "beta, weight floor away from key frames (reference)", within(0, 1));
    v("w_s", w_s, "omega_s, proximity term of the saliency (reference)", at_least(0));
    v("w_v", w_v, "omega_v, velocity term of the saliency (reference)", at_least(0));
    v("w_a", w_a, "omega_a, acceleration term of the saliency (reference)", at_least(0));
  }
};

// Projection heads E_i, E_t, E_f and their one optimiser.
struct HeadConfig {
  int hidden = 256;
  int out = 64;
  double lr = 1e-4;
  bool train = true;
  int every = 1;
  bool bf16_gemm = false;

  template <class V>
  void visit(V& v) {
    v("hidden", hidden, "hidden width of each projection MLP (reference)", at_least(1));
    v("out", out, "dimension of the shared unit-norm space (reference)", at_least(1));
    v("lr", lr, "Adam step size of the heads (reference)", above(0));
    v("train", train, "false = ablation 'no feedback alignment': frozen random heads");
    v("every", every, "train heads every k-th update: 1 = paper; more trades alignment for speed",
      at_least(1));
    v("bf16_gemm", bf16_gemm,
      "opt-in: the heads' GEMMs on bfloat16 operands, sums in float32 (as sac.bf16_gemm)");
  }
};

// Alignment losses L_bce, L_nce and the symmetric refinement L_sym.
struct AlignConfig {
  double tau_bce = 0.25;
  double tau_nce = 0.07;
  double lambda_bce = 1.0;
  double lambda_nce = 1.0;
  double u_clip = 3.0;
  int64_t sym_start_step = 25000;
  double tau_sym = 0.07;
  double label_smoothing = 0.05;
  double lambda_align = 0.02;
  double lambda_uni = 1e-3;

  template <class V>
  void visit(V& v) {
    v("tau_bce", tau_bce, "BCE logit temperature (reference)", above(0));
    v("tau_nce", tau_nce, "InfoNCE temperature (reference)", above(0));
    v("lambda_bce", lambda_bce, "weight of L_bce (reference)", at_least(0));
    v("lambda_nce", lambda_nce, "weight of L_nce (reference)", at_least(0));
    v("u_clip", u_clip, "upper clip of the per-row weights u_t (reference)", above(0));
    v("sym_start_step", sym_start_step, "env step from which L_sym runs (reference)", at_least(0));
    v("tau_sym", tau_sym, "temperature of L_sym (reference)", above(0));
    v("label_smoothing", label_smoothing, "label smoothing of L_sym (reference)", within(0, 1));
    v("lambda_align", lambda_align, "weight of the alignment regulariser (reference)", at_least(0));
    v("lambda_uni", lambda_uni, "weight of the uniformity regulariser (reference)", at_least(0));
  }
};

// FuRL's ranking losses on cos(z_t, z_y) and its positive/negative embedding store.
struct RankingConfig {
  bool enabled = true;
  double margin = 0.1;
  double goal_margin = 0.25;
  int lag = 10;
  int store_capacity = 20000;
  int sample = 256;

  template <class V>
  void visit(V& v) {
    v("enabled", enabled, "lagea also trains E_i/E_t with FuRL's ranking (reference)");
    v("margin", margin, "ranking margin on cos(z_t, z_y) (FuRL)", at_least(0));
    v("goal_margin", goal_margin, "raw goal-distance gap that orders a pre-success pair (FuRL)",
      at_least(0));
    v("lag", lag, "steps between a positive and its lagged positive (FuRL)", at_least(1));
    v("store_capacity", store_capacity, "positive and negative store size each (FuRL)",
      at_least(1));
    v("sample", sample, "store samples per update, the SAC batch size (FuRL)", at_least(1));
  }
};

// Shaped reward: potentials, deltas, fusion.
struct RewardConfig {
  double tau_goal = 0.05;
  double tau_f = 0.15;
  double gamma = 0.99;
  double alpha_base = 0.5;
  double alpha_min = 0.2;
  double alpha_max = 0.95;
  bool absolute = false;
  bool linear_delta = false;
  bool drop = false;

  template <class V>
  void visit(V& v) {
    v("tau_goal", tau_goal, "slope of the goal potential and its delta (reference)", above(0));
    v("tau_f", tau_f, "slope of the feedback delta (reference)", above(0));
    v("gamma", gamma, "shaping discount, the SAC discount (reference)", within(0, 1));
    v("alpha_base", alpha_base, "feedback share per unit of instruction agreement (reference)",
      at_least(0));
    v("alpha_min", alpha_min, "lower clip of alpha (reference)", within(0, 1));
    v("alpha_max", alpha_max, "upper clip of alpha (reference)", within(0, 1));
    v("absolute", absolute, "ablation: absolute similarities instead of temporal deltas");
    v("linear_delta", linear_delta,
      "deltas (gamma after - before) / 2, no tanh: exactly potential-based (docs/probe.md)");
    v("drop", drop, "ablation: drop goal/feedback terms and gating, keep the rho schedule");
  }
};

// Adaptive shaping coefficient rho.
struct RhoConfig {
  double min = 0.05;
  double max = 0.99;
  double ema_rate = 0.01;
  bool adaptive = true;
  double fixed = 0.5;
  bool reference_scaling = true;
  double base = 0.25;
  double clip = 0.25;

  template <class V>
  void visit(V& v) {
    v("min", min, "rho at full progress (reference)", at_least(0));
    v("max", max, "rho at zero progress (reference)", at_least(0));
    v("ema_rate", ema_rate, "success EMA rate per episode (reference)", within(0, 1));
    v("adaptive", adaptive, "false = ablation 'keep all, drop adaptive rho'");
    v("fixed", fixed, "rho of the fixed-rho ablation: about the middle of [min, max]", at_least(0));
    v("reference_scaling", reference_scaling, "scale by base and clip to +-clip (reference)");
    v("base", base, "reference's base rho multiplying the schedule", at_least(0));
    v("clip", clip, "reference's bound on |m rho r~|", at_least(0));
  }
};

// Relay RL (FuRL): a plain sparse-reward agent takes turns with the main agent.
struct RelayConfig {
  bool enabled = true;
  std::string freqs = "50,100,150,200";
  double noise_std = 0.2;
  int stop_after_positive = 2500;

  template <class V>
  void visit(V& v) {
    v("enabled", enabled,
      "lagea also runs relay RL (the reference code behind the paper's numbers; Algorithm 1 has "
      "none; docs/shaping.md has the measurement); relay, furl* always do");
    v("freqs", freqs, "comma-separated relay_freq choices drawn per episode (FuRL)");
    v("noise_std", noise_std, "std of the plain agent's action noise (FuRL)", at_least(0));
    v("stop_after_positive", stop_after_positive,
      "positive-path frames after which relay stops (FuRL)", at_least(0));
  }
};

struct ShapingConfig {
  double vlm_scale = 0.05;
  KeyFrameConfig key_frames;
  HeadConfig heads;
  AlignConfig align;
  RankingConfig ranking;
  RewardConfig reward;
  RhoConfig rho;
  RelayConfig relay;

  template <class V>
  void visit(V& v) {
    v("vlm_scale", vlm_scale, "weight of the VLM cosine in the liv/relay/furl rewards (FuRL)",
      at_least(0));
    v.section("key_frames", key_frames);
    v.section("heads", heads);
    v.section("align", align);
    v.section("ranking", ranking);
    v.section("reward", reward);
    v.section("rho", rho);
    v.section("relay", relay);
  }
};

}  // namespace lagea::shaping

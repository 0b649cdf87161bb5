// Every number of LaGEA's shaping and of the baselines, with its default and why (docs/shaping.md).
// Defaults follow the paper; where it is silent, the reference code (shared/reference/method.md).
#pragma once

#include <cstdint>
#include <string>

namespace lagea::shaping {

// Key frames and per-step weights (paper "Key Frame Generation").
struct KeyFrameConfig {
  std::string mode = "saliency";  // how key frames are chosen
  std::string space = "raw";      // embeddings the goal-similarity curve uses
  int max_frames = 16;            // M
  int half_window = 2;            // h of the triangular kernel
  float floor = 0.25f;            // beta, weight far from any key frame (before normalising)
  float w_s = 0.5f;               // saliency weight of the proximity z-score
  float w_v = 0.3f;               // saliency weight of |velocity|
  float w_a = 0.2f;               // saliency weight of |acceleration|

  template <class V>
  void visit(V& v) {
    v.choice("mode", mode, {"saliency", "uniform", "random", "even", "vlm"},
             "saliency: paper; uniform: all weights 1; random/even: ablations; vlm: VLM's indices");
    v.choice("space", space, {"raw", "projected"},
             "raw: cos of encoder embeddings (paper eq.); projected: E_i space (Algorithm 1)");
    v("max_frames", max_frames, "M, key frames per episode (reference)");
    v("half_window", half_window, "h, triangular kernel half-width in steps (reference)");
    v("floor", floor, "beta, weight floor away from key frames (reference)");
    v("w_s", w_s, "omega_s, proximity term of the saliency (reference)");
    v("w_v", w_v, "omega_v, velocity term of the saliency (reference)");
    v("w_a", w_a, "omega_a, acceleration term of the saliency (reference)");
  }
};

// Projection heads E_i, E_t, E_f and their one optimiser.
struct HeadConfig {
  int hidden = 256;   // Linear(in, hidden) -> ReLU -> Linear(hidden, out)
  int out = 64;       // shared-space dimension
  double lr = 1e-4;   // Adam step size
  bool train = true;  // false: the "no feedback alignment" ablation (heads stay at random init)
  int every = 1;      // train the heads on every k-th update

  template <class V>
  void visit(V& v) {
    v("hidden", hidden, "hidden width of each projection MLP (reference)");
    v("out", out, "dimension of the shared unit-norm space (reference)");
    v("lr", lr, "Adam step size of the heads (reference)");
    v("train", train, "false = ablation 'no feedback alignment': frozen random heads");
    v("every", every, "train heads every k-th update: 1 = paper; more trades alignment for speed");
  }
};

// Alignment losses L_bce, L_nce and the symmetric refinement L_sym.
struct AlignConfig {
  double tau_bce = 0.25;           // psi / tau_bce is the BCE logit
  double tau_nce = 0.07;           // InfoNCE temperature
  double lambda_bce = 1.0;         // weight of L_bce in L_align
  double lambda_nce = 1.0;         // weight of L_nce in L_align
  double u_clip = 3.0;             // per-row weights u_t clipped to [0, u_clip]
  int64_t sym_start_step = 25000;  // L_sym runs from this env step once a success exists
  double tau_sym = 0.07;           // temperature of L_sym's two cross-entropies
  double label_smoothing = 0.05;   // L_sym target smoothing
  double lambda_align = 0.02;      // weight of E||z_t - z_f||^2
  double lambda_uni = 1e-3;        // weight of the uniformity term

  template <class V>
  void visit(V& v) {
    v("tau_bce", tau_bce, "BCE logit temperature (reference)");
    v("tau_nce", tau_nce, "InfoNCE temperature (reference)");
    v("lambda_bce", lambda_bce, "weight of L_bce (reference)");
    v("lambda_nce", lambda_nce, "weight of L_nce (reference)");
    v("u_clip", u_clip, "upper clip of the per-row weights u_t (reference)");
    v("sym_start_step", sym_start_step, "env step from which L_sym runs (reference)");
    v("tau_sym", tau_sym, "temperature of L_sym (reference)");
    v("label_smoothing", label_smoothing, "label smoothing of L_sym (reference)");
    v("lambda_align", lambda_align, "weight of the alignment regulariser (reference)");
    v("lambda_uni", lambda_uni, "weight of the uniformity regulariser (reference)");
  }
};

// FuRL's ranking losses on cos(z_t, z_y) and its positive/negative embedding store.
struct RankingConfig {
  bool enabled = true;         // lagea runs them too (reference); furl always does
  double margin = 0.1;         // required cosine gap of a ranked pair
  double goal_margin = 0.25;   // pre-success pair is ranked if raw goal distances differ this much
  int lag = 10;                // a positive frame must beat the frame this many steps before it
  int store_capacity = 20000;  // frames kept in each of the positive and negative stores
  int sample = 256;            // pairs drawn from the stores per update

  template <class V>
  void visit(V& v) {
    v("enabled", enabled, "lagea also trains E_i/E_t with FuRL's ranking (reference)");
    v("margin", margin, "ranking margin on cos(z_t, z_y) (FuRL)");
    v("goal_margin", goal_margin, "raw goal-distance gap that orders a pre-success pair (FuRL)");
    v("lag", lag, "steps between a positive and its lagged positive (FuRL)");
    v("store_capacity", store_capacity, "positive and negative store size each (FuRL)");
    v("sample", sample, "store samples per update, the SAC batch size (FuRL)");
  }
};

// Shaped reward: potentials, deltas, fusion.
struct RewardConfig {
  double tau_goal = 0.05;   // goal potential and goal delta slope
  double tau_f = 0.15;      // feedback delta slope
  double gamma = 0.99;      // shaping discount
  double alpha_base = 0.5;  // alpha = clip(alpha_base * agreement, alpha_min, alpha_max)
  double alpha_min = 0.2;
  double alpha_max = 0.95;
  bool absolute = false;  // ablation: potentials of the next frame instead of deltas
  bool drop = false;      // ablation "drop all, keep adaptive rho": r~ = 0

  template <class V>
  void visit(V& v) {
    v("tau_goal", tau_goal, "slope of the goal potential and its delta (reference)");
    v("tau_f", tau_f, "slope of the feedback delta (reference)");
    v("gamma", gamma, "shaping discount, the SAC discount (reference)");
    v("alpha_base", alpha_base, "feedback share per unit of instruction agreement (reference)");
    v("alpha_min", alpha_min, "lower clip of alpha (reference)");
    v("alpha_max", alpha_max, "upper clip of alpha (reference)");
    v("absolute", absolute, "ablation: absolute similarities instead of temporal deltas");
    v("drop", drop, "ablation: drop goal/feedback terms and gating, keep the rho schedule");
  }
};

// Adaptive shaping coefficient rho.
struct RhoConfig {
  double min = 0.05;              // rho when progress P = 1
  double max = 0.99;              // rho when P = 0
  double ema_rate = 0.01;         // success EMA step per episode
  bool adaptive = true;           // false: ablation "fixed rho"
  double fixed = 0.5;             // rho when not adaptive
  bool reference_scaling = true;  // multiply by base and clip the shaping term (reference)
  double base = 0.25;             // reference's base rho
  double clip = 0.25;             // reference's clip of the shaping term

  template <class V>
  void visit(V& v) {
    v("min", min, "rho at full progress (reference)");
    v("max", max, "rho at zero progress (reference)");
    v("ema_rate", ema_rate, "success EMA rate per episode (reference)");
    v("adaptive", adaptive, "false = ablation 'keep all, drop adaptive rho'");
    v("fixed", fixed, "rho of the fixed-rho ablation: about the middle of [min, max]");
    v("reference_scaling", reference_scaling, "scale by base and clip to +-clip (reference)");
    v("base", base, "reference's base rho multiplying the schedule");
    v("clip", clip, "reference's bound on |m rho r~|");
  }
};

// Relay RL (FuRL): a plain sparse-reward agent takes turns with the main agent.
struct RelayConfig {
  std::string freqs = "50,100,150,200";  // relay_freq choices, one drawn per episode
  double noise_std = 0.2;                // Gaussian action noise of the plain agent
  int stop_after_positive = 2500;        // relay ends for good after this many success frames

  template <class V>
  void visit(V& v) {
    v("freqs", freqs, "comma-separated relay_freq choices drawn per episode (FuRL)");
    v("noise_std", noise_std, "std of the plain agent's action noise (FuRL)");
    v("stop_after_positive", stop_after_positive, "success frames after which relay stops (FuRL)");
  }
};

struct ShapingConfig {
  double vlm_scale = 0.05;                   // liv/relay/furl: r = r_task + vlm_scale * cos
  KeyFrameConfig key_frames;
  HeadConfig heads;
  AlignConfig align;
  RankingConfig ranking;
  RewardConfig reward;
  RhoConfig rho;
  RelayConfig relay;

  template <class V>
  void visit(V& v) {
    v("vlm_scale", vlm_scale, "weight of the VLM cosine in the liv/relay/furl rewards (FuRL)");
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

// `lagea fit-encoder`: an image encoder fitted in-domain, since no pretrained weights can be had.
// Scripted-expert episodes (positives) and uniform-random ones (negatives) are rendered on
// training seeds; a small CNN (fitted_network.h) is trained with the LIV objective (VIP's
// time-contrastive value loss toward the episode's success frames and toward the instruction's
// embedding, plus goal-frame/instruction InfoNCE; docs/encoders.md has the equations); the result
// is probed on held-out seeds against `pixels` and saved as a TorchScript module carrying its
// metadata, which `fitted:FILE` (and `torchscript:FILE`) load. Deterministic for a seed and a
// libtorch thread count.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "encoders/probe.h"

namespace lagea::encoders {

struct FittedNetworkConfig {
  int channels = 16;
  int dim = 256;

  template <class V>
  void visit(V& v) {
    v("channels", channels,
      "first layer's channels (then 2x, 2x): 16 keeps an 84-px frame near 0.1 ms", at_least(1));
    v("dim", dim, "embedding length; LIV's is 1024, 256 suffices for one scene family",
      at_least(1));
  }
};

struct FitConfig {
  // training episodes: seeds seed .. seed + episodes - 1, far from the probe's 0, 1, 2, ...
  ProbeConfig data{.env = {.variant = "random", .seed = 1000}, .episodes = 30};
  int probe_episodes = 3;  // held-out probe seeds: probe_seed .. probe_seed + probe_episodes - 1
  int64_t probe_seed = 0;  // probe-encoder's default seeds, so its numbers reproduce the metadata
  FittedNetworkConfig network;
  // 4000 updates of 16 (same frames as 2000 of 32): MT10 mean Spearman 0.876 -> 0.895, AUC
  // 0.936 -> 0.961 (docs/encoders.md)
  int steps = 4000;
  int batch = 16;               // expert transitions per update (and as many random ones)
  double learning_rate = 3e-3;  // from scratch, not LIV's fine-tuning 1e-5 (measured on reach)
  bool decay = true;            // step size falls linearly to 0: MT10 mean Spearman 0.835 -> 0.876
  double gamma = 0.98;          // LIV's/VIP's discount
  int max_gap = 1;              // transitions (o_t, o_t+k), k uniform in 1..max_gap (VIP: 1)
  // An expert slower than this many steps to success has its time scaled to it, so that the
  // discount (horizon 1 / (1 - gamma) = 50) does not flatten the middle of its episode: upstream
  // door-open (~300 steps) and button-press-topdown (~270). 0: off.
  double time_scale = 100;
  // The network subtracts the training frames' mean frame first, so that what moves, not the
  // static scene, makes frames differ from the first update on.
  bool subtract_mean_frame = true;
  // V = value_scale * cosine spans 2 value_scale, and the value must span 1/(1 - gamma) = 50:
  // at 10 frames far from the goal saturate (drawer-close Spearman 0.33, door-open 0.53; at 60
  // 0.74 and 0.93)
  double value_scale = 60;
  double language_weight = 1.0;  // weight of the language-goal VIP term and the InfoNCE term
  double temperature = 0.1;      // InfoNCE temperature on cosine similarities (CLIP's start)
  int64_t seed = 1;              // network weights and batch draws

  template <class V>
  void visit(V& v) {
    v.section("data", data);
    v("probe_episodes", probe_episodes, "held-out expert/random episodes probed after fitting",
      at_least(1));
    v("probe_seed", probe_seed, "first held-out seed (probe-encoder's default is 0)", at_least(0));
    v.section("network", network);
    v("steps", steps, "Adam updates", at_least(1));
    v("batch", batch, "expert transitions per update, plus as many random ones", at_least(2));
    v("learning_rate", learning_rate, "Adam step size", above(0));
    v("decay", decay, "the step size falls linearly from learning_rate to 0 over the updates");
    v("gamma", gamma, "discount of the VIP value (LIV uses 0.98)", within(0, 1));
    v("max_gap", max_gap, "longest k of the k-step transitions (1: VIP's consecutive frames)",
      at_least(1));
    v("time_scale", time_scale,
      "an expert episode longer than this many steps to its first success counts its frames "
      "as steps of T / time_scale frames (0: every frame a step)",
      at_least(0));
    v("subtract_mean_frame", subtract_mean_frame,
      "the network subtracts the training frames' mean (saved in the module) from its input");
    v("value_scale", value_scale,
      "V(o; g) = value_scale x cos: its span, 2 x value_scale, must cover the value's 1/(1 - "
      "gamma) = 50 steps",
      above(0));
    v("language_weight", language_weight, "weight of the language terms (0: image goals only)",
      at_least(0));
    v("temperature", temperature, "InfoNCE temperature", above(0));
    v("seed", seed, "network initialisation and batch sampling", at_least(0));
  }
};

struct FitLossPoint {
  int step = 0;
  double total = 0, image = 0, language = 0, alignment = 0;  // means since the previous point
};

struct FitTaskScore {
  std::string task;
  ProbeScore fitted, pixels;  // on the held-out seeds, same frames
};

struct FitReport {
  std::vector<FitLossPoint> losses;
  std::vector<FitTaskScore> probe;
  double render_s = 0, fit_s = 0, probe_s = 0;
  nlohmann::json metadata;  // what `out`'s metadata says
};

// Fits on `tasks`, writes `out` (TorchScript) and `out`.json (the metadata, also inside the
// module), with a progress line per tenth of the updates on `log`; `render_workers` threads
// render the episodes (the result does not depend on it). Throws lagea::Error for a bad config,
// overlapping training and probe seeds, or a task whose expert never succeeds.
FitReport fit_encoder(const FitConfig& config, const std::vector<std::string>& tasks,
                      const std::filesystem::path& out, std::FILE* log, int render_workers = 1);

// Means over the tasks of a fit's held-out probe: its metadata's "probe" array.
struct ProbeMeans {
  double fitted_spearman = 0, fitted_auc = 0, pixels_spearman = 0, pixels_auc = 0;
};
ProbeMeans mean_probe(const nlohmann::json& probe);

// The name of the metadata inside a fitted module (torch::jit::ExtraFilesMap).
inline constexpr const char* kFittedMetadataName = "lagea_fitted_encoder.json";

}  // namespace lagea::encoders

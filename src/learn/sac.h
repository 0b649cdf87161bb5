// Soft Actor-Critic (Haarnoja et al. 2018) with a learned temperature, as in the LaGEA/FuRL
// reference code. The algorithm reads top to bottom in sac.cc: networks, acting, update.
// This header stays torch-free; batches and rewards come in as float arrays.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "learn/archive.h"
#include "learn/replay_buffer.h"

namespace lagea::learn {

// Intra-op threads of libtorch for this process (libtorch's own default is not to be relied on;
// with the simulator busy on the other core, 1 is fastest: platform.md).
void set_torch_threads(int threads);

struct SacConfig {
  int hidden = 256;
  double actor_lr = 1e-4;
  double critic_lr = 1e-4;
  double alpha_lr = 1e-4;
  double gamma = 0.99;
  double tau = 0.01;
  double init_log_alpha = 0.0;
  double target_entropy_scale = 0.5;
  double min_std = 1e-3;
  int batch_size = 256;
  bool parallel_critics = true;
  bool bf16_gemm = false;

  template <class V>
  void visit(V& v) {
    v("hidden", hidden, "width of both hidden layers, actor and critics (reference)", at_least(1));
    v("actor_lr", actor_lr, "Adam step size of the actor (reference)", above(0));
    v("critic_lr", critic_lr, "Adam step size of the twin critics (reference)", above(0));
    v("alpha_lr", alpha_lr, "Adam step size of log alpha (reference)", above(0));
    v("gamma", gamma, "discount (reference)", within(0, 1));
    v("tau", tau, "Polyak rate of the target critics, every update (reference)", within(0, 1));
    v("init_log_alpha", init_log_alpha, "initial log temperature, alpha = 1 (reference)",
      any_value());
    v("target_entropy_scale", target_entropy_scale,
      "target entropy = -scale * |A|, -2 for 4-D actions (reference)", any_value());
    v("min_std", min_std,
      "std = softplus(.) + min_std keeps the policy Gaussian proper (reference)", above(0));
    v("batch_size", batch_size, "transitions per update (reference)", at_least(1));
    v("parallel_critics", parallel_critics,
      "the twin critics on two threads when the run leaves the second core free (plain SAC, "
      "LIV): the same numbers, ~15-20 % off an update here");
    v("bf16_gemm", bf16_gemm,
      "opt-in: the networks' GEMMs on bfloat16 operands, sums in float32 (~1.7x the GEMM rate "
      "on AVX-512 BF16; changes the numbers; speed and learning effect: "
      "docs/results/bf16-gemm.md)");
  }
};

// What one update measured, for metrics.csv.
struct SacStats {
  double critic_loss = 0;  // sum of both critics' mean squared TD errors
  double actor_loss = 0;
  double alpha_loss = 0;
  double alpha = 0;    // temperature used in this update
  double q_mean = 0;   // mean of both critics on the batch
  double entropy = 0;  // -mean log pi of fresh actions on the batch
};

class Sac {
 public:
  // Every weight is drawn from a torch generator seeded with `seed` (no global torch RNG).
  Sac(const SacConfig& config, int obs_dim, int action_dim, uint64_t seed);
  ~Sac();
  Sac(Sac&&) noexcept;
  Sac& operator=(Sac&&) noexcept;

  // Writes the action for one observation: a policy sample, or tanh(mean) if deterministic.
  void act(std::span<const float> obs, bool deterministic, std::span<float> action);
  // One gradient step of critics, actor and temperature, then the target update. `reward`
  // (batch.size) replaces batch.reward so that reward shaping decides what the critic sees.
  // With parallel_critics, the second critic takes the second core when the caller says it is
  // free (nothing else of the run works during this update); a lone SAC has it.
  SacStats update(const Batch& batch, std::span<const float> reward, bool second_core_free = true);

  // Networks, optimiser states, log alpha and generator state, as records named prefix + "...".
  void save(ArchiveWriter& out, const std::string& prefix) const;
  void restore(const ArchiveReader& in, const std::string& prefix);

  // Every learnable and target value flattened in a fixed order, for equality checks.
  std::vector<float> parameters() const;
  const SacConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lagea::learn

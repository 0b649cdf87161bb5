// LaGEA's shaped reward for a batch (paper "Reward Generation", "Dynamic Reward Shaping").
// Embeddings are unit-norm: z (B x d) frames, z_y and z_g (d) instruction and goal image,
// z_f (B x d) each row's episode feedback.
#pragma once

#include <ATen/core/Tensor.h>

#include <utility>
#include <vector>

#include "shaping/config.h"

namespace lagea::shaping {

// The arguments of phi's two tanh terms, (0.5(<z,a>+1) - 0.5)/tau for a = z_y, z_g   (B x 2)
at::Tensor goal_potential_args(const at::Tensor& z, const at::Tensor& z_y, const at::Tensor& z_g,
                               double tau);
// phi = 0.5 [tanh((0.5(<z,z_y>+1) - 0.5)/tau) + tanh((0.5(<z,z_g>+1) - 0.5)/tau)]   (B)
at::Tensor goal_potential(const at::Tensor& z, const at::Tensor& z_y, const at::Tensor& z_g,
                          double tau);
// psi = <z, z_f> row by row   (B)
at::Tensor feedback_potential(const at::Tensor& z, const at::Tensor& z_f);
// (gamma after - before) / tau, the argument of potential_delta's tanh
at::Tensor potential_delta_arg(const at::Tensor& before, const at::Tensor& after, double gamma,
                               double tau);
// tanh((gamma after - before) / tau); with `linear`, (gamma after - before) / 2: a potential in
// [-1, 1] keeps it in [-1, 1], and its discounted sum telescopes, which a tanh of slope 1 / tau
// breaks wherever one step moves the potential by more than ~tau
at::Tensor potential_delta(const at::Tensor& before, const at::Tensor& after, double gamma,
                           double tau, bool linear = false);
// clip(alpha_base (1 + <z_y, z_f>) / 2, alpha_min, alpha_max)   (B)
at::Tensor fusion_alpha(const at::Tensor& z_y, const at::Tensor& z_f, const RewardConfig& config);
// clip((1 - alpha) r_goal + alpha r_fb, -1, 1)
at::Tensor fuse(const at::Tensor& r_goal, const at::Tensor& r_fb, const at::Tensor& alpha);

// P = max(success EMA, (fraction of rows with r_goal > 0)^2)
double progress(double success_ema, const at::Tensor& r_goal);
// adaptive: rho_min + (rho_max - rho_min)(1 - P); else the fixed value; times base when
// reference_scaling
double shaping_rho(double progress, const RhoConfig& config);
// r_task + m rho r~, m = [r_task < 0]; the term clipped to +-clip when reference_scaling
at::Tensor final_reward(const at::Tensor& r_task, const at::Tensor& r_tilde, double rho,
                        const RhoConfig& config);

struct ShapedInputs {
  at::Tensor z_before, z_after;  // (B x d) frames before and after the action
  at::Tensor z_f;                // (B x d)
  at::Tensor z_y, z_g;           // (d)
  at::Tensor key_weight;         // (B) w^_t
  at::Tensor has_feedback;       // (B) 1/0: rows without feedback get alpha = 0
  at::Tensor r_task;             // (B)
};

struct ShapedReward {
  at::Tensor reward;   // (B) what the critic trains on
  at::Tensor r_goal;   // (B)
  at::Tensor r_fb;     // (B)
  at::Tensor alpha;    // (B)
  at::Tensor r_tilde;  // (B)
  // (B) the potentials phi and psi of the frames before and after the action, for statistics
  at::Tensor phi_before, phi_after, psi_before, psi_after;
  double progress = 0;
  double rho = 0;
};

// The whole chain: potentials, deltas (or absolute potentials), fusion, rho, failure mask.
ShapedReward shaped_reward(const ShapedInputs& in, double success_ema, const RewardConfig& reward,
                           const RhoConfig& rho);

// A tanh argument counts as saturated from here: tanh(2) = 0.964, slope 0.07, so a change of
// the argument there barely moves the reward.
constexpr double kSaturatedArg = 2.0;

// Whether the shaping carries a signal, beyond batch means that potential-based deltas keep near
// zero by construction. Means and population stds over the batch; "feedback" statistics over the
// rows with feedback (NaN when none has); delta saturation NaN under reward.absolute and
// reward.linear_delta.
struct SignalStats {
  double cos_goal_mean, cos_goal_std;    // <z_t, z_g>, frames after the action
  double cos_instr_mean, cos_instr_std;  // <z_t, z_y>
  double psi_mean, psi_std;              // <z_t, z_f> (feedback rows)
  double phi_saturated;     // fraction of phi's tanh arguments (both terms, t and t+1) saturated
  double r_goal_saturated;  // fraction of r_goal's delta arguments saturated
  double r_fb_saturated;    // fraction of r_fb's delta arguments saturated (feedback rows)
  double r_goal_std, r_fb_std;
  double shaping_mean, shaping_std;  // the term the critic gets on top of r_task: m rho r~
};
SignalStats signal_stats(const ShapedInputs& in, const ShapedReward& r, const RewardConfig& reward);
// (metrics column, value) of every field, in a fixed order.
std::vector<std::pair<const char*, double>> named(const SignalStats& s);

}  // namespace lagea::shaping

#include "shaping/reward.h"

#include <torch/torch.h>

#include <algorithm>

namespace lagea::shaping {

at::Tensor goal_potential(const at::Tensor& z, const at::Tensor& z_y, const at::Tensor& z_g,
                          double tau) {
  auto term = [&](const at::Tensor& anchor) {
    return torch::tanh((0.5 * (z.matmul(anchor) + 1.0) - 0.5) / tau);
  };
  return 0.5 * (term(z_y) + term(z_g));
}

at::Tensor feedback_potential(const at::Tensor& z, const at::Tensor& z_f) {
  return (z * z_f).sum(1);
}

at::Tensor potential_delta(const at::Tensor& before, const at::Tensor& after, double gamma,
                           double tau) {
  return torch::tanh((gamma * after - before) / tau);
}

at::Tensor fusion_alpha(const at::Tensor& z_y, const at::Tensor& z_f, const RewardConfig& config) {
  at::Tensor agreement = 0.5 * (1.0 + z_f.matmul(z_y));
  return (config.alpha_base * agreement).clamp(config.alpha_min, config.alpha_max);
}

at::Tensor fuse(const at::Tensor& r_goal, const at::Tensor& r_fb, const at::Tensor& alpha) {
  return ((1.0 - alpha) * r_goal + alpha * r_fb).clamp(-1.0, 1.0);
}

double progress(double success_ema, const at::Tensor& r_goal) {
  double improving = (r_goal > 0).to(torch::kDouble).mean().item<double>();
  return std::max(success_ema, improving * improving);
}

double shaping_rho(double progress, const RhoConfig& config) {
  double rho =
      config.adaptive ? config.min + (config.max - config.min) * (1.0 - progress) : config.fixed;
  return config.reference_scaling ? config.base * rho : rho;
}

at::Tensor final_reward(const at::Tensor& r_task, const at::Tensor& r_tilde, double rho,
                        const RhoConfig& config) {
  at::Tensor mask = (r_task < 0).to(r_tilde.scalar_type());
  at::Tensor term = mask * rho * r_tilde;
  if (config.reference_scaling) term = term.clamp(-config.clip, config.clip);
  return r_task + term;
}

ShapedReward shaped_reward(const ShapedInputs& in, double success_ema, const RewardConfig& reward,
                           const RhoConfig& rho) {
  ShapedReward out;
  at::Tensor phi_before = goal_potential(in.z_before, in.z_y, in.z_g, reward.tau_goal);
  at::Tensor phi_after = goal_potential(in.z_after, in.z_y, in.z_g, reward.tau_goal);
  at::Tensor psi_before = feedback_potential(in.z_before, in.z_f);
  at::Tensor psi_after = feedback_potential(in.z_after, in.z_f);
  if (reward.absolute) {
    out.r_goal = phi_after;
    out.r_fb = in.key_weight * psi_after;
  } else {
    out.r_goal = potential_delta(phi_before, phi_after, reward.gamma, reward.tau_goal);
    out.r_fb = in.key_weight * potential_delta(psi_before, psi_after, reward.gamma, reward.tau_f);
  }
  out.alpha = fusion_alpha(in.z_y, in.z_f, reward) * in.has_feedback;
  out.r_tilde = reward.drop ? torch::zeros_like(out.r_goal) : fuse(out.r_goal, out.r_fb, out.alpha);
  out.progress = progress(success_ema, out.r_goal);
  out.rho = shaping_rho(out.progress, rho);
  out.reward = final_reward(in.r_task, out.r_tilde, out.rho, rho);
  return out;
}

}  // namespace lagea::shaping

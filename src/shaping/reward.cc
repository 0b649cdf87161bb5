#include "shaping/reward.h"

#include <torch/torch.h>

#include <algorithm>
#include <limits>

namespace lagea::shaping {

at::Tensor goal_potential_args(const at::Tensor& z, const at::Tensor& z_y, const at::Tensor& z_g,
                               double tau) {
  auto arg = [&](const at::Tensor& anchor) { return (0.5 * (z.matmul(anchor) + 1.0) - 0.5) / tau; };
  return torch::stack({arg(z_y), arg(z_g)}, 1);
}

at::Tensor goal_potential(const at::Tensor& z, const at::Tensor& z_y, const at::Tensor& z_g,
                          double tau) {
  at::Tensor terms = torch::tanh(goal_potential_args(z, z_y, z_g, tau));
  return 0.5 * (terms.select(1, 0) + terms.select(1, 1));
}

at::Tensor feedback_potential(const at::Tensor& z, const at::Tensor& z_f) {
  return (z * z_f).sum(1);
}

at::Tensor potential_delta_arg(const at::Tensor& before, const at::Tensor& after, double gamma,
                               double tau) {
  return (gamma * after - before) / tau;
}

at::Tensor potential_delta(const at::Tensor& before, const at::Tensor& after, double gamma,
                           double tau, bool linear) {
  if (linear) return potential_delta_arg(before, after, gamma, 2.0);
  return torch::tanh(potential_delta_arg(before, after, gamma, tau));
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
  out.phi_before = goal_potential(in.z_before, in.z_y, in.z_g, reward.tau_goal);
  out.phi_after = goal_potential(in.z_after, in.z_y, in.z_g, reward.tau_goal);
  out.psi_before = feedback_potential(in.z_before, in.z_f);
  out.psi_after = feedback_potential(in.z_after, in.z_f);
  if (reward.absolute) {
    out.r_goal = out.phi_after;
    out.r_fb = in.key_weight * out.psi_after;
  } else {
    out.r_goal = potential_delta(out.phi_before, out.phi_after, reward.gamma, reward.tau_goal,
                                 reward.linear_delta);
    out.r_fb = in.key_weight * potential_delta(out.psi_before, out.psi_after, reward.gamma,
                                               reward.tau_f, reward.linear_delta);
  }
  out.alpha = fusion_alpha(in.z_y, in.z_f, reward) * in.has_feedback;
  out.r_tilde = reward.drop ? torch::zeros_like(out.r_goal) : fuse(out.r_goal, out.r_fb, out.alpha);
  out.progress = progress(success_ema, out.r_goal);
  out.rho = shaping_rho(out.progress, rho);
  out.reward = final_reward(in.r_task, out.r_tilde, out.rho, rho);
  return out;
}

namespace {

constexpr double kNotReported = std::numeric_limits<double>::quiet_NaN();

double mean_of(const at::Tensor& x) {
  return x.numel() > 0 ? x.mean().item<double>() : kNotReported;
}
double std_of(const at::Tensor& x) {
  return x.numel() > 0 ? x.std(/*unbiased=*/false).item<double>() : kNotReported;
}
double saturated(const at::Tensor& arg) {
  return mean_of((arg.abs() >= kSaturatedArg).to(torch::kDouble));
}

}  // namespace

SignalStats signal_stats(const ShapedInputs& in, const ShapedReward& r,
                         const RewardConfig& reward) {
  torch::NoGradGuard no_grad;
  at::Tensor fb = in.has_feedback > 0.5;
  at::Tensor cos_goal = in.z_after.matmul(in.z_g), cos_instr = in.z_after.matmul(in.z_y);
  at::Tensor phi_args =
      torch::cat({goal_potential_args(in.z_before, in.z_y, in.z_g, reward.tau_goal),
                  goal_potential_args(in.z_after, in.z_y, in.z_g, reward.tau_goal)});
  at::Tensor shaping = r.reward - in.r_task;
  SignalStats s{};
  s.cos_goal_mean = mean_of(cos_goal), s.cos_goal_std = std_of(cos_goal);
  s.cos_instr_mean = mean_of(cos_instr), s.cos_instr_std = std_of(cos_instr);
  s.psi_mean = mean_of(r.psi_after.masked_select(fb)),
  s.psi_std = std_of(r.psi_after.masked_select(fb));
  s.phi_saturated = saturated(phi_args);
  s.r_goal_saturated = s.r_fb_saturated = kNotReported;
  if (!reward.absolute && !reward.linear_delta) {
    s.r_goal_saturated =
        saturated(potential_delta_arg(r.phi_before, r.phi_after, reward.gamma, reward.tau_goal));
    s.r_fb_saturated =
        saturated(potential_delta_arg(r.psi_before, r.psi_after, reward.gamma, reward.tau_f)
                      .masked_select(fb));
  }
  s.r_goal_std = std_of(r.r_goal), s.r_fb_std = std_of(r.r_fb.masked_select(fb));
  s.shaping_mean = mean_of(shaping), s.shaping_std = std_of(shaping);
  return s;
}

std::vector<std::pair<const char*, double>> named(const SignalStats& s) {
  return {{"cos_goal_mean", s.cos_goal_mean},
          {"cos_goal_std", s.cos_goal_std},
          {"cos_instr_mean", s.cos_instr_mean},
          {"cos_instr_std", s.cos_instr_std},
          {"psi_mean", s.psi_mean},
          {"psi_std", s.psi_std},
          {"phi_saturated", s.phi_saturated},
          {"r_goal_saturated", s.r_goal_saturated},
          {"r_fb_saturated", s.r_fb_saturated},
          {"r_goal_std", s.r_goal_std},
          {"r_fb_std", s.r_fb_std},
          {"shaping_mean", s.shaping_mean},
          {"shaping_std", s.shaping_std}};
}

}  // namespace lagea::shaping

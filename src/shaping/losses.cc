#include "shaping/losses.h"

#include <torch/torch.h>

namespace lagea::shaping {
namespace {

// Row-weighted mean of per-row losses; weights are treated as constants.
at::Tensor weighted_mean(const at::Tensor& per_row, const at::Tensor& w) {
  return (per_row * w).sum() / w.sum().clamp_min(1e-8);
}

// Cross-entropy of each row of `logits` (n x n) against the diagonal target smoothed by eps:
// target (1 - eps) one-hot + eps / n, so CE_i = -(1 - eps) logp_ii - (eps / n) sum_j logp_ij.
at::Tensor smoothed_diagonal_ce(const at::Tensor& logits, double eps) {
  at::Tensor logp = torch::log_softmax(logits, 1);
  return -(1.0 - eps) * logp.diagonal() - (eps / logits.size(1)) * logp.sum(1);
}

}  // namespace

at::Tensor row_weights(const at::Tensor& key_weight, const at::Tensor& z_img,
                       const at::Tensor& z_goal, double clip) {
  torch::NoGradGuard no_grad;
  at::Tensor proximity = (z_img.matmul(z_goal) + 1.0) / 2.0;
  at::Tensor u = key_weight * (0.5 + 0.5 * proximity);
  u = u / u.mean().clamp_min(1e-8);
  return u.clamp(0.0, clip);
}

at::Tensor bce_loss(const at::Tensor& psi, const at::Tensor& y, const at::Tensor& u, double tau) {
  at::Tensor per_row =
      torch::binary_cross_entropy_with_logits(psi / tau, y, {}, {}, at::Reduction::None);
  return weighted_mean(per_row, u);
}

at::Tensor nce_loss(const at::Tensor& z_f, const at::Tensor& z_img, const at::Tensor& y,
                    const at::Tensor& u, double tau) {
  at::Tensor rows = y > 0.5;
  if (!rows.any().item<bool>()) return (z_f.sum() + z_img.sum()) * 0.0;
  at::Tensor logits = z_f.matmul(z_img.t()) / tau;  // (B x B): feedback i vs image j
  at::Tensor per_row = -torch::log_softmax(logits, 1).diagonal();
  return weighted_mean(per_row.masked_select(rows), u.masked_select(rows));
}

SymLoss sym_loss(const at::Tensor& z_img, const at::Tensor& z_f, const at::Tensor& w,
                 const AlignConfig& config) {
  at::Tensor weights = w.detach();
  at::Tensor logits = z_f.matmul(z_img.t()) / config.tau_sym;  // feedback -> image
  at::Tensor ce_fi = weighted_mean(smoothed_diagonal_ce(logits, config.label_smoothing), weights);
  at::Tensor ce_if =
      weighted_mean(smoothed_diagonal_ce(logits.t(), config.label_smoothing), weights);
  SymLoss out;
  out.ce = 0.5 * (ce_fi + ce_if);
  out.align = (z_img - z_f).pow(2).sum(1).mean();
  at::Tensor all = torch::cat({z_img, z_f}, 0);
  int64_t n = all.size(0);
  // unit vectors: ||a - b||^2 = 2 - 2 <a, b>
  at::Tensor sq = (2.0 - 2.0 * all.matmul(all.t())).clamp_min(0.0);
  // the n diagonal terms are exp(0) = 1 each; drop them from the sum instead of masking
  at::Tensor off_diagonal = torch::exp(-2.0 * sq).sum() - torch::exp(-2.0 * sq.diagonal()).sum();
  out.uniform = (off_diagonal / static_cast<double>(n * (n - 1))).log();
  out.total = out.ce + config.lambda_align * out.align + config.lambda_uni * out.uniform;
  return out;
}

at::Tensor margin_loss(const at::Tensor& high, const at::Tensor& low, double margin,
                       const at::Tensor& mask) {
  at::Tensor hinge = torch::relu(margin + low - high);
  return (mask.defined() ? hinge * mask : hinge).mean();
}

at::Tensor goal_ranking_loss(const at::Tensor& score, const at::Tensor& goal_dist, double margin,
                             double dist_margin) {
  // pair (i, j): row i is closer to the goal than row j by more than dist_margin
  at::Tensor closer = (goal_dist.unsqueeze(0) - goal_dist.unsqueeze(1)) > dist_margin;
  at::Tensor gap = score.unsqueeze(1) - score.unsqueeze(0);  // score_i - score_j
  return (torch::relu(margin - gap) * closer.to(score.scalar_type())).sum() / score.size(0);
}

}  // namespace lagea::shaping

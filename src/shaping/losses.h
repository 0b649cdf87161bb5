// Alignment losses of the projection heads (paper "Feedback Alignment") and FuRL's ranking
// losses. Inputs are unit-norm embeddings: z_img (B x d), z_f (B x d), z_goal (d).
#pragma once

#include <ATen/core/Tensor.h>

#include "shaping/config.h"

namespace lagea::shaping {

// u_t = key_weight * (0.5 + 0.5 (cos(z_t, z_g) + 1) / 2), scaled to mean 1, clipped to [0, clip];
// detached: a weight says how much a row counts, it is not itself trained.
at::Tensor row_weights(const at::Tensor& key_weight, const at::Tensor& z_img,
                       const at::Tensor& z_goal, double clip);

// sum_t u_t BCE(sigmoid(psi_t / tau), y_t) / sum_t u_t.
at::Tensor bce_loss(const at::Tensor& psi, const at::Tensor& y, const at::Tensor& u, double tau);

// Over success rows i: u_i CE(softmax_j <z_f_i, z_img_j> / tau, i), normalised by their sum u;
// zero (with gradient) when the batch has no success row.
at::Tensor nce_loss(const at::Tensor& z_f, const at::Tensor& z_img, const at::Tensor& y,
                    const at::Tensor& u, double tau);

struct SymLoss {
  at::Tensor total;    // ce + lambda_align align + lambda_uni uniform
  at::Tensor ce;       // (CE_fi + CE_if) / 2, row-weighted, label-smoothed
  at::Tensor align;    // mean ||z_t - z_f||^2
  at::Tensor uniform;  // log mean_{a != b} exp(-2 ||z_a - z_b||^2) over images and feedback
};
// `w` are L_sym's row weights (caller: key weight * (0.5 + 0.5 y) * goal proximity).
SymLoss sym_loss(const at::Tensor& z_img, const at::Tensor& z_f, const at::Tensor& w,
                 const AlignConfig& config);

// mean_i relu(margin + low_i - high_i) * mask_i over all rows (FuRL): `high` must beat `low` by
// margin where mask_i = 1; an undefined mask counts every row.
at::Tensor margin_loss(const at::Tensor& high, const at::Tensor& low, double margin,
                       const at::Tensor& mask = {});

// Pre-success ranking over all pairs of the batch: when raw goal distance d_j exceeds d_i by more
// than dist_margin, score_i must beat score_j by margin. Summed over such pairs and divided by the
// batch size B (FuRL), not averaged over the pairs that count.
at::Tensor goal_ranking_loss(const at::Tensor& score, const at::Tensor& goal_dist, double margin,
                             double dist_margin);

}  // namespace lagea::shaping

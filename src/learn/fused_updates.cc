#include "learn/fused_updates.h"

#include <torch/torch.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "learn/adam_state.h"

// This file is compiled with -fno-math-errno (so that sqrt vectorises; it sets no errno either
// way here) and -ffp-contract=off (a multiply-add is fused only where std::fma says so).
namespace lagea::learn {
namespace {

bool has_fma() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}

// libtorch's order per element: m = m b1 + (1 - b1) g (its add with alpha is an FMA);
// v = v b2 + ((1 - b2) g) g (addcmul, an FMA); w += (-lr / c1) m / (sqrt(v) / sqrt(c2) + eps).
struct AdamScalars {
  float beta1, one_minus_beta1, beta2, one_minus_beta2, sqrt_c2, eps, step;
};

__attribute__((target("avx2,fma"))) void adam_loop(int64_t n, float* __restrict w,
                                                   const float* __restrict g, float* __restrict m,
                                                   float* __restrict v, AdamScalars s) {
  for (int64_t i = 0; i < n; ++i) {
    float mi = std::fma(g[i], s.one_minus_beta1, m[i] * s.beta1);
    float vi = std::fma(s.one_minus_beta2 * g[i], g[i], v[i] * s.beta2);
    w[i] = w[i] + s.step * mi / (std::sqrt(vi) / s.sqrt_c2 + s.eps);
    m[i] = mi;
    v[i] = vi;
  }
}

// lerp for |weight| < 0.5: t + weight (e - t), an FMA in libtorch's kernel
__attribute__((target("avx2,fma"))) void lerp_loop(int64_t n, float* __restrict t,
                                                   const float* __restrict e, float weight) {
  for (int64_t i = 0; i < n; ++i) t[i] = std::fma(weight, e[i] - t[i], t[i]);
}

bool dense_float(const at::Tensor& t) {
  return t.defined() && t.layout() == at::kStrided && t.scalar_type() == at::kFloat &&
         t.is_contiguous();
}

}  // namespace

void adam_step(torch::optim::Adam& adam) {
  LAGEA_CHECK(adam.param_groups().size() == 1);
  auto& group = adam.param_groups()[0];
  const auto& o = static_cast<const torch::optim::AdamOptions&>(group.options());
  LAGEA_CHECK(o.weight_decay() == 0 && !o.amsgrad());
  bool fused = has_fma();
  for (const auto& p : group.params()) {
    if (p.grad().defined()) fused = fused && dense_float(p) && dense_float(p.grad());
  }
  if (!fused) {
    adam.step();
    return;
  }
  for (const auto& p : group.params()) {
    if (!p.grad().defined()) continue;
    auto& slot = adam.state()[adam_state_key(p)];
    if (!slot) {  // as libtorch's first step creates it
      auto fresh = std::make_unique<torch::optim::AdamParamState>();
      fresh->step(0);
      fresh->exp_avg(torch::zeros_like(p, at::MemoryFormat::Preserve));
      fresh->exp_avg_sq(torch::zeros_like(p, at::MemoryFormat::Preserve));
      slot = std::move(fresh);
    }
    auto& state = static_cast<torch::optim::AdamParamState&>(*slot);
    state.step(state.step() + 1);
    auto [beta1, beta2] = o.betas();
    double c1 = 1 - std::pow(beta1, state.step()), c2 = 1 - std::pow(beta2, state.step());
    AdamScalars s{float(beta1),         float(1 - beta1), float(beta2),         float(1 - beta2),
                  float(std::sqrt(c2)), float(o.eps()),   float(-(o.lr() / c1))};
    adam_loop(p.numel(), p.data_ptr<float>(), p.grad().data_ptr<float>(),
              state.exp_avg().data_ptr<float>(), state.exp_avg_sq().data_ptr<float>(), s);
  }
}

void lerp_in_place(at::Tensor& target, const at::Tensor& end, double weight) {
  LAGEA_CHECK(target.sizes() == end.sizes());
  if (!(weight >= 0 && weight < 0.5) || !has_fma() || !dense_float(target) || !dense_float(end)) {
    target.lerp_(end, weight);
    return;
  }
  lerp_loop(target.numel(), target.data_ptr<float>(), end.data_ptr<float>(), float(weight));
}

}  // namespace lagea::learn

#include "learn/fused_updates.h"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "learn/adam_state.h"

namespace lagea::learn {
namespace {

at::Tensor draw(int64_t n, at::Generator& gen) { return at::empty({n}).normal_(0.0, 1.0, gen); }

// Adam's step, fused, against libtorch's: the same parameters and moments, bit for bit, over
// sizes that exercise the vector loops' tails (1 is SAC's log alpha), across steps whose bias
// corrections differ, with a parameter that has no gradient (skipped by both).
TEST(FusedUpdates, AdamStepIsLibtorchsBitForBit) {
  for (int64_t n : {1, 7, 33, 154626}) {
    auto gen = at::make_generator<at::CPUGeneratorImpl>(n);
    at::Tensor start = draw(n, gen), idle = draw(3, gen);
    at::Tensor p = start.clone().requires_grad_(true), q = start.clone().requires_grad_(true);
    at::Tensor p_idle = idle.clone().requires_grad_(true),
               q_idle = idle.clone().requires_grad_(true);
    torch::optim::Adam theirs({p, p_idle}, torch::optim::AdamOptions(3e-4));
    torch::optim::Adam ours({q, q_idle}, torch::optim::AdamOptions(3e-4));
    for (int step = 0; step < 5; ++step) {
      at::Tensor g = draw(n, gen);
      p.mutable_grad() = g.clone();
      q.mutable_grad() = g.clone();
      theirs.step();
      adam_step(ours);
      ASSERT_TRUE(torch::equal(p, q)) << "n " << n << " step " << step;
    }
    EXPECT_TRUE(torch::equal(p_idle, idle));
    EXPECT_TRUE(torch::equal(q_idle, idle));
    auto moments = [](torch::optim::Adam& adam, const at::Tensor& param) {
      auto& s = static_cast<torch::optim::AdamParamState&>(*adam.state().at(adam_state_key(param)));
      return std::tuple{s.step(), s.exp_avg(), s.exp_avg_sq()};
    };
    auto [step_p, m_p, v_p] = moments(theirs, p);
    auto [step_q, m_q, v_q] = moments(ours, q);
    EXPECT_EQ(step_p, step_q);
    EXPECT_TRUE(torch::equal(m_p, m_q));
    EXPECT_TRUE(torch::equal(v_p, v_q));
  }
}

TEST(FusedUpdates, LerpIsLibtorchsBitForBit) {
  for (double weight : {0.01, 0.3, 0.7}) {  // 0.7 takes libtorch's other branch (not fused)
    for (int64_t n : {1, 33, 154626}) {
      auto gen = at::make_generator<at::CPUGeneratorImpl>(n);
      at::Tensor target = draw(n, gen), end = draw(n, gen);
      at::Tensor theirs = target.clone(), ours = target.clone();
      theirs.lerp_(end, weight);
      lerp_in_place(ours, end, weight);
      EXPECT_TRUE(torch::equal(theirs, ours)) << "weight " << weight << " n " << n;
    }
  }
}

}  // namespace
}  // namespace lagea::learn

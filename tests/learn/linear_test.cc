#include "learn/linear.h"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <tuple>

namespace lagea::learn {
namespace {

struct Case {
  at::Tensor x, weight, bias;
};

Case random_case(int64_t rows, int64_t in, int64_t out, uint64_t seed) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(seed);
  auto draw = [&](at::IntArrayRef shape) {
    return at::empty(shape).normal_(0.0, 1.0, gen).requires_grad_(true);
  };
  return {draw({rows, in}), draw({out, in}), draw({out})};
}

// The same loss through learn::linear and through libtorch's own linear: values and all three
// gradients agree to float rounding.
void expect_matches_libtorch(const Case& c, const at::Tensor& x_used) {
  auto upstream = torch::randn({x_used.size(0), c.weight.size(0)});
  auto ours = (linear(x_used, c.weight, c.bias) * upstream).sum();
  auto ours_grads = torch::autograd::grad({ours}, {c.x, c.weight, c.bias});
  auto theirs = (torch::nn::functional::linear(x_used, c.weight, c.bias) * upstream).sum();
  auto their_grads = torch::autograd::grad({theirs}, {c.x, c.weight, c.bias});
  EXPECT_NEAR(ours.item<double>(), theirs.item<double>(), 1e-3 * std::abs(theirs.item<double>()));
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(torch::allclose(ours_grads[i], their_grads[i], 1e-4, 1e-4)) << "gradient " << i;
  }
}

TEST(Linear, MatchesLibtorchForwardAndBackward) {
  for (auto [rows, in, out] : {std::tuple{256, 43, 256}, {1, 39, 8}, {7, 256, 1}}) {
    auto c = random_case(rows, in, out, 1);
    expect_matches_libtorch(c, c.x);
  }
}

TEST(Linear, LeavesTheBiasAloneForOneRow) {
  auto c = random_case(1, 6, 3, 4);
  auto before = c.bias.detach().clone();
  linear(c.x, c.weight, c.bias);
  EXPECT_TRUE(torch::equal(c.bias.detach(), before));
}

TEST(Linear, TakesNonContiguousInput) {
  auto c = random_case(16, 32, 8, 2);
  auto x_t = c.x.t().contiguous().detach().requires_grad_(true);  // (32 x 16)
  Case transposed{x_t, c.weight, c.bias};
  expect_matches_libtorch(transposed, x_t.t());  // a strided (16 x 32) view
}

TEST(Linear, InitUniformDrawsFromTheCallersGenerator) {
  auto make = [] { return torch::nn::Sequential(torch::nn::Linear(10, 5)); };
  auto a = make(), b = make(), c = make();
  auto gen_a = at::make_generator<at::CPUGeneratorImpl>(7);
  auto gen_b = at::make_generator<at::CPUGeneratorImpl>(7);
  auto gen_c = at::make_generator<at::CPUGeneratorImpl>(8);
  init_uniform(*a, gen_a);
  init_uniform(*b, gen_b);
  init_uniform(*c, gen_c);
  auto params = [](torch::nn::Sequential& s) {
    return torch::cat({s[0]->as<torch::nn::LinearImpl>()->weight.flatten(),
                       s[0]->as<torch::nn::LinearImpl>()->bias});
  };
  EXPECT_TRUE(torch::equal(params(a), params(b)));
  EXPECT_FALSE(torch::equal(params(a), params(c)));
  EXPECT_LE(params(a).abs().max().item<double>(), 1.0 / std::sqrt(10.0));
}

}  // namespace
}  // namespace lagea::learn

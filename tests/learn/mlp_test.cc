#include "learn/mlp.h"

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

// The same loss through a one-layer learn::mlp and through libtorch's own linear: values and all
// three gradients agree to float rounding.
void expect_matches_libtorch(const Case& c, const at::Tensor& x_used) {
  auto upstream = torch::randn({x_used.size(0), c.weight.size(0)});
  auto ours = (mlp(x_used, {c.weight, c.bias}) * upstream).sum();
  auto ours_grads = torch::autograd::grad({ours}, {c.x, c.weight, c.bias});
  auto theirs = (torch::nn::functional::linear(x_used, c.weight, c.bias) * upstream).sum();
  auto their_grads = torch::autograd::grad({theirs}, {c.x, c.weight, c.bias});
  EXPECT_NEAR(ours.item<double>(), theirs.item<double>(), 1e-3 * std::abs(theirs.item<double>()));
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(torch::allclose(ours_grads[i], their_grads[i], 1e-4, 1e-4)) << "gradient " << i;
  }
}

TEST(Mlp, OneLayerMatchesLibtorchForwardAndBackward) {
  for (auto [rows, in, out] : {std::tuple{256, 43, 256}, {1, 39, 8}, {7, 256, 1}}) {
    auto c = random_case(rows, in, out, 1);
    expect_matches_libtorch(c, c.x);
  }
}

TEST(Mlp, LeavesTheBiasAloneForOneRow) {
  auto c = random_case(1, 6, 3, 4);
  auto before = c.bias.detach().clone();
  mlp(c.x, {c.weight, c.bias});
  EXPECT_TRUE(torch::equal(c.bias.detach(), before));
}

TEST(Mlp, TakesNonContiguousInput) {
  auto c = random_case(16, 32, 8, 2);
  auto x_t = c.x.t().contiguous().detach().requires_grad_(true);  // (32 x 16)
  Case transposed{x_t, c.weight, c.bias};
  expect_matches_libtorch(transposed, x_t.t());  // a strided (16 x 32) view
}

// A three-layer mlp is one node, and its numbers are those of one-layer mlps with torch::relu
// between them, bit for bit: the output and every gradient, for each set of inputs that
// needs one (the SAC actor update needs x's only, the heads' "before" rows none).
TEST(Mlp, DeepIsLayerByLayerBitForBit) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(5);
  auto draw = [&](at::IntArrayRef shape) { return at::empty(shape).normal_(0.0, 0.5, gen); };
  const at::Tensor x = draw({64, 43}), upstream = draw({64, 3});
  const std::vector<at::Tensor> layers = {draw({32, 43}), draw({32}),    draw({32, 32}),
                                          draw({32}),     draw({3, 32}), draw({3})};
  // which of x, W1, b1, ..., b3 need gradients
  for (std::vector<bool> needs : {std::vector<bool>(7, true),
                                  {true, false, false, false, false, false, false},
                                  {false, false, false, false, false, true, true},
                                  {false, true, false, false, false, false, false}}) {
    auto leaves = [&] {
      std::vector<at::Tensor> v{x.clone()};
      for (const auto& l : layers) v.push_back(l.clone());
      for (size_t i = 0; i < v.size(); ++i) v[i].requires_grad_(needs[i]);
      return v;
    };
    auto a = leaves(), b = leaves();
    at::Tensor fused = mlp(a[0], {a[1], a[2], a[3], a[4], a[5], a[6]});
    at::Tensor h = torch::relu(mlp(b[0], {b[1], b[2]}));
    at::Tensor chained = mlp(torch::relu(mlp(h, {b[3], b[4]})), {b[5], b[6]});
    EXPECT_TRUE(torch::equal(fused, chained));
    std::vector<at::Tensor> wanted_a, wanted_b;
    for (size_t i = 0; i < needs.size(); ++i) {
      if (needs[i]) wanted_a.push_back(a[i]), wanted_b.push_back(b[i]);
    }
    auto grads_a = torch::autograd::grad({(fused * upstream).sum()}, wanted_a);
    auto grads_b = torch::autograd::grad({(chained * upstream).sum()}, wanted_b);
    for (size_t i = 0; i < grads_a.size(); ++i) {
      EXPECT_TRUE(torch::equal(grads_a[i], grads_b[i])) << "gradient " << i;
    }
  }
}

// twin_mlp on two threads is stack({mlp, mlp}) bit for bit: output and gradients, for the
// critic update (both MLPs' weights), the actor update (x only) and all at once, and in bf16.
TEST(Mlp, TwinIsTwoStackedBitForBit) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(6);
  auto draw = [&](at::IntArrayRef shape) { return at::empty(shape).normal_(0.0, 0.5, gen); };
  const at::Tensor x = draw({64, 43}), upstream = draw({2, 64, 1});
  std::vector<at::Tensor> layers;  // the first MLP's W1, b1, W2, b2, then the second's
  for (int net = 0; net < 2; ++net) {
    for (auto shape : {std::vector<int64_t>{32, 43}, {32}, {1, 32}, {1}})
      layers.push_back(draw(shape));
  }
  for (auto [x_needs, layers_need, precision] : {std::tuple{false, true, GemmPrecision::fp32},
                                                 {true, false, GemmPrecision::fp32},
                                                 {true, true, GemmPrecision::fp32},
                                                 {true, true, GemmPrecision::bf16}}) {
    auto leaves = [&] {
      std::vector<at::Tensor> v{x.clone().requires_grad_(x_needs)};
      for (const auto& l : layers) v.push_back(l.clone().requires_grad_(layers_need));
      return v;
    };
    auto a = leaves(), b = leaves();
    auto first = [](const std::vector<at::Tensor>& v) {
      return std::vector<at::Tensor>(v.begin() + 1, v.begin() + 5);
    };
    auto second = [](const std::vector<at::Tensor>& v) {
      return std::vector<at::Tensor>(v.begin() + 5, v.end());
    };
    at::Tensor parallel = twin_mlp(a[0], first(a), second(a), /*parallel=*/true, precision);
    at::Tensor stacked =
        torch::stack({mlp(b[0], first(b), precision), mlp(b[0], second(b), precision)});
    EXPECT_TRUE(torch::equal(parallel, stacked));
    std::vector<at::Tensor> wanted_a, wanted_b;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i].requires_grad()) wanted_a.push_back(a[i]), wanted_b.push_back(b[i]);
    }
    auto grads_a = torch::autograd::grad({(parallel * upstream).sum()}, wanted_a);
    auto grads_b = torch::autograd::grad({(stacked * upstream).sum()}, wanted_b);
    ASSERT_EQ(grads_a.size(), grads_b.size());
    for (size_t i = 0; i < grads_a.size(); ++i) {
      EXPECT_TRUE(torch::equal(grads_a[i], grads_b[i])) << "gradient " << i;
    }
  }
}

// A pass done ahead (mlp_ahead, outside autograd) and attached later gives mlp()'s output and
// gradients bit for bit, in both precisions, the input's gradient included.
TEST(Mlp, APassDoneAheadIsTheDirectOneBitForBit) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(8);
  auto draw = [&](at::IntArrayRef shape) { return at::empty(shape).normal_(0.0, 0.5, gen); };
  const at::Tensor upstream = draw({16, 4});
  std::vector<at::Tensor> init{draw({16, 24}), draw({32, 24}), draw({32}), draw({4, 32}),
                               draw({4})};
  for (auto precision : {GemmPrecision::fp32, GemmPrecision::bf16}) {
    auto leaves = [&] {
      std::vector<at::Tensor> v;
      for (const auto& t : init) v.push_back(t.clone().requires_grad_(true));
      return v;
    };
    auto a = leaves(), b = leaves();
    std::vector<at::Tensor> layers_a(a.begin() + 1, a.end()), layers_b(b.begin() + 1, b.end());
    MlpPass pass = mlp_ahead(a[0], layers_a, precision);
    EXPECT_FALSE(pass.y.requires_grad());
    at::Tensor attached = mlp(pass, a[0], layers_a), direct = mlp(b[0], layers_b, precision);
    EXPECT_TRUE(torch::equal(attached, direct));
    auto grads_a = torch::autograd::grad({(attached * upstream).sum()}, a);
    auto grads_b = torch::autograd::grad({(direct * upstream).sum()}, b);
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(torch::equal(grads_a[i], grads_b[i])) << "gradient " << i;
    }
  }
}

at::Tensor rounded(const at::Tensor& x) { return x.detach().to(at::kBFloat16).to(at::kFloat); }

// With bf16 operands a layer is the float GEMM of the rounded input and weight; its backward
// rounds the output gradient for the GEMMs (dW = dy^T x, dx = dy W) but sums the bias's unrounded.
TEST(Mlp, Bf16IsTheFloatGemmOfRoundedOperands) {
  for (auto [rows, in, out] : {std::tuple{256, 256, 256}, {1, 39, 8}, {7, 43, 1}}) {
    auto c = random_case(rows, in, out, 3);
    auto dy = torch::randn({rows, out});
    auto y = mlp(c.x, {c.weight, c.bias}, GemmPrecision::bf16);
    auto grads = torch::autograd::grad({(y * dy).sum()}, {c.x, c.weight, c.bias});
    auto want_y = rounded(c.x).mm(rounded(c.weight).t()) + c.bias.detach();
    EXPECT_TRUE(torch::allclose(y, want_y, 1e-5, 1e-5));
    EXPECT_TRUE(torch::allclose(grads[0], rounded(dy).mm(rounded(c.weight)), 1e-5, 1e-5));
    EXPECT_TRUE(torch::allclose(grads[1], rounded(dy).t().mm(rounded(c.x)), 1e-5, 1e-5));
    EXPECT_TRUE(torch::equal(grads[2], dy.sum(0)));
    // and it is not the float32 layer: bf16 keeps 8 bits of mantissa
    EXPECT_FALSE(torch::allclose(y, mlp(c.x, {c.weight, c.bias}), 1e-5, 1e-5));
  }
}

// Between layers the ReLU's output is rounded as the next layer's input, and the ReLU's gradient
// mask is that of the (sign-keeping) rounded activation.
TEST(Mlp, Bf16DeepRoundsEveryLayersInput) {
  auto c = random_case(32, 20, 16, 8);
  auto second = random_case(16, 16, 4, 9);  // its weight and bias: layer 2
  auto y = mlp(c.x, {c.weight, c.bias, second.weight, second.bias}, GemmPrecision::bf16);
  auto h = torch::relu(rounded(c.x).mm(rounded(c.weight).t()) + c.bias.detach());
  auto want = rounded(h).mm(rounded(second.weight).t()) + second.bias.detach();
  EXPECT_TRUE(torch::allclose(y, want, 1e-5, 1e-5));
  auto dy = torch::randn({32, 4});
  auto dx = torch::autograd::grad({(y * dy).sum()}, {c.x})[0];
  auto dh = rounded(dy).mm(rounded(second.weight)) * (h > 0);
  EXPECT_TRUE(torch::allclose(dx, rounded(dh).mm(rounded(c.weight)), 1e-5, 1e-5));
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

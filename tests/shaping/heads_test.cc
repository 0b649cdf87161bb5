#include "shaping/heads.h"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

namespace lagea::shaping {
namespace {

// shaping.heads.bf16_gemm is off by default; on, the same heads (same seed, same weights)
// project through bfloat16 GEMM operands: unit rows a rounding away from the float ones.
TEST(ProjectionHeads, Bf16GemmIsAnOptInThatOnlyRounds) {
  EXPECT_FALSE(HeadConfig{}.bf16_gemm);
  const Dims dims{.image = 96, .text = 32, .feedback = 48};
  HeadConfig bf16_config;
  bf16_config.bf16_gemm = true;
  ProjectionHeads fp32(dims, HeadConfig{}, 3), bf16(dims, bf16_config, 3);
  auto gen = at::make_generator<at::CPUGeneratorImpl>(4);
  const at::Tensor frames = at::empty({16, 96}).normal_(0.0, 1.0, gen);
  const at::Tensor a = fp32.image(frames), b = bf16.image(frames);
  EXPECT_FALSE(torch::equal(a, b));
  EXPECT_TRUE(torch::allclose(a, b, 0.0, 0.05));  // 8 mantissa bits: ~0.4 % per operand
  EXPECT_TRUE(torch::allclose(b.norm(2, 1), torch::ones({16}), 1e-5, 1e-5));
}

}  // namespace
}  // namespace lagea::shaping

// Fully connected layers for every MLP the learners train (SAC's actor and critics, the shaping
// heads): y = x W^T + b with its gradients, on oneDNN's single-precision GEMM.
//
// Why not torch::nn::Linear's addmm: libtorch sends float GEMMs to OpenBLAS, whose kernel choice
// an environment variable can pin (this machine pins AVX2 kernels on an AVX-512 CPU); oneDNN
// picks its kernels from the CPU itself. Measured here at 256 x 256 x 256 on one thread: about
// 2x the GFLOPS (bench/sac_update_bench prints the effect on a whole SAC update).
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>
#include <torch/nn/module.h>

#include <vector>

namespace lagea::learn {

// The GEMMs' operands: float32, or rounded to bfloat16 (inputs, weights and output gradients;
// sums, outputs and gradients stay float32). bf16 is an opt-in: ~1.7x the GEMM rate on this
// AVX-512 BF16 CPU for 8 bits of mantissa instead of 24.
enum class GemmPrecision { fp32, bf16 };

// A config's bf16_gemm switch as a precision.
inline GemmPrecision gemm_precision(bool bf16) {
  return bf16 ? GemmPrecision::bf16 : GemmPrecision::fp32;
}

// A multilayer perceptron: x (B x in) through layers = {W1, b1, W2, b2, ...}, Wk (out x in) and
// bk (out), y = x Wk^T + bk with a ReLU between layers and none after the last; float32,
// differentiable in x and every layer. It is one autograd node, not one per layer and per ReLU:
// measured on SAC's update, that saves about 5 % of it. The arithmetic is the same GEMMs and bias
// sums, in the same order, as one-layer calls with torch::relu between them, so the numbers are
// too (tests/learn/mlp_test.cc checks it bit for bit). Each backward computes only the gradients
// the graph task needs (actor updates skip the critics' weight gradients).
// With GemmPrecision::bf16 the same, its GEMMs on bfloat16 operands.
at::Tensor mlp(const at::Tensor& x, at::TensorList layers,
               GemmPrecision precision = GemmPrecision::fp32);

// mlp()'s forward pass done ahead, outside autograd: its output and what its backward needs.
struct MlpPass {
  at::Tensor y;
  std::vector<at::Tensor> saved;
};
MlpPass mlp_ahead(const at::Tensor& x, at::TensorList layers,
                  GemmPrecision precision = GemmPrecision::fp32);
// mlp(x, layers, precision) from its pass done ahead (the layers unchanged since): the same
// output and gradients, its autograd node made now, where mlp() would make it, so the graph and
// the order in which the engine sums gradients are those of mlp() called here.
at::Tensor mlp(const MlpPass& pass, const at::Tensor& x, at::TensorList layers);

// Two MLPs of the same depth on one input, (2 x B x out): stack({mlp(x, first), mlp(x, second)}),
// bit for bit. With `parallel` the second runs on libtorch's inter-op thread while the caller runs
// the first, forward and backward (one autograd node for both): SAC's twin critics are
// independent, so the second core can take one of them.
at::Tensor twin_mlp(const at::Tensor& x, at::TensorList first, at::TensorList second, bool parallel,
                    GemmPrecision precision = GemmPrecision::fp32);

// Every torch::nn::Linear inside `module` gets PyTorch's default, U(-1/sqrt(fan_in),
// 1/sqrt(fan_in)) for weights and biases, drawn from the caller's generator (runs are reproducible
// from their seed, no global RNG).
void init_uniform(torch::nn::Module& module, at::Generator& gen);

// Multiply-adds done by mlp()'s GEMMs in this process so far, forward and backward, on every
// thread: the learners' arithmetic, from which the throughput benchmark states the loop's floor.
int64_t gemm_multiply_adds();

}  // namespace lagea::learn

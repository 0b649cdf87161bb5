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

namespace lagea::learn {

// x (B x in), weight (out x in), bias (out) -> (B x out); float32, differentiable in all three.
// Each backward computes only the gradients the graph task needs (actor updates skip the
// critics' weight gradients).
at::Tensor linear(const at::Tensor& x, const at::Tensor& weight, const at::Tensor& bias);

// Every torch::nn::Linear inside `module` gets PyTorch's default, U(-1/sqrt(fan_in),
// 1/sqrt(fan_in)) for weights and biases, drawn from the caller's generator (runs are reproducible
// from their seed, no global RNG).
void init_uniform(torch::nn::Module& module, at::Generator& gen);

// Multiply-adds done by linear()'s GEMMs in this process so far, forward and backward, on every
// thread: the learners' arithmetic, from which the throughput benchmark states the loop's floor.
int64_t gemm_multiply_adds();

}  // namespace lagea::learn

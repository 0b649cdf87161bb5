// Optimiser arithmetic as one loop per parameter instead of one libtorch op per term: the same
// float operations in the same order (libtorch's kernels fuse a multiply-add where its own code
// says so, and so do these), so the same bits; tests/learn/fused_updates_test.cc compares them.
// Measured on SAC's critic (155k values, one thread): Adam's step 133 -> 63 us, the Polyak update
// 97 -> 13 us. On a CPU without AVX2/FMA they call libtorch's own ops instead.
#pragma once

#include <ATen/core/Tensor.h>
#include <torch/optim/adam.h>

namespace lagea::learn {

// torch::optim::Adam::step() for optimisers without weight decay or amsgrad (all of ours);
// parameters without a gradient are skipped, as there.
void adam_step(torch::optim::Adam& adam);

// target.lerp_(end, weight); fused for 0 <= weight < 0.5 (a Polyak rate) on contiguous floats.
void lerp_in_place(at::Tensor& target, const at::Tensor& end, double weight);

}  // namespace lagea::learn

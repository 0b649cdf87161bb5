// The fitted encoder's network (internal to the encoders layer): a small CNN over S-px frames,
// built as a TorchScript module from the start, so the module that is trained is the module that
// is saved and that `fitted:FILE` / `torchscript:FILE` load: one definition of the forward pass.
#pragma once

#include <torch/script.h>

#include <cstdint>
#include <vector>

#include "encoders/fit_encoder.h"

namespace lagea::encoders {

// For size-px frames. Weights He-normal from lagea::Rng(seed), biases zero, and a zero mean frame
// (set_mean_frame sets it); throws lagea::Error for a config whose frames are too small for the
// three convolutions.
torch::jit::Module make_fitted_network(const FittedNetworkConfig& config, int size, uint64_t seed);

// The (3 x S x S) preprocessed frame the network subtracts from its input (a saved buffer, not
// trained).
void set_mean_frame(torch::jit::Module& module, const torch::Tensor& mean);

// Side of the last convolution's map for S-px frames; 0 when the frames are too small.
int fitted_feature_side(int size);

// The module's trainable tensors, in registration order.
std::vector<torch::Tensor> network_parameters(const torch::jit::Module& module);

// (batch x 3 x S x S) preprocessed frames -> (batch x dim).
torch::Tensor run_network(torch::jit::Module& module, const torch::Tensor& frames);

}  // namespace lagea::encoders

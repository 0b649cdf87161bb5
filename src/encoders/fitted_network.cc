#include "encoders/fitted_network.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"
#include "core/rng.h"

namespace lagea::encoders {
namespace {

// Layer shapes: an 8x8 stride-4 patch layer (a 3-channel 3x3 convolution is oneDNN's slow case),
// then 4x4 stride 2 and 3x3 stride 1, as the DQN/DrQ encoders for 84-px frames; the map is
// flattened, not pooled, so where things are survives into the embedding.
struct Conv {
  int kernel, stride;
};
constexpr Conv kConvs[] = {{8, 4}, {4, 2}, {3, 1}};

// The forward pass, compiled by TorchScript from this source when the module is made.
constexpr const char* kForward = R"JIT(
def forward(self, x):
    x = torch.relu(torch.conv2d(x - self.mean_frame, self.conv0_w, self.conv0_b, [4, 4]))
    x = torch.relu(torch.conv2d(x, self.conv1_w, self.conv1_b, [2, 2]))
    x = torch.relu(torch.conv2d(x, self.conv2_w, self.conv2_b, [1, 1]))
    return torch.addmm(self.out_b, torch.flatten(x, 1), self.out_w)
)JIT";

torch::Tensor he_normal(std::vector<int64_t> shape, int64_t fan_in, Rng& rng) {
  auto w = torch::empty(shape);
  const double stddev = std::sqrt(2.0 / static_cast<double>(fan_in));
  float* p = w.data_ptr<float>();
  for (int64_t i = 0; i < w.numel(); ++i) p[i] = static_cast<float>(rng.normal(0, stddev));
  return w;
}

}  // namespace

torch::jit::Module make_fitted_network(const FittedNetworkConfig& config, int size, uint64_t seed) {
  const int side = fitted_feature_side(size);
  if (side < 1) {
    fail("fitted encoder frames of {} px are too small (expected >= 36 px)", size);
  }
  if (config.channels < 1 || config.dim < 1) {
    fail("fitted encoder channels {} / dim {} are invalid (expected >= 1)", config.channels,
         config.dim);
  }
  Rng rng(seed);
  torch::jit::Module module("LageaFittedImageEncoder");
  const auto add = [&module](const std::string& name, torch::Tensor value) {
    module.register_parameter(name, value.set_requires_grad(true), false);
  };
  const int64_t widths[] = {config.channels, 2 * config.channels, 2 * config.channels};
  int64_t in = 3;
  for (int l = 0; l < 3; ++l) {
    const int64_t k = kConvs[l].kernel;
    add(fmt::format("conv{}_w", l), he_normal({widths[l], in, k, k}, in * k * k, rng));
    add(fmt::format("conv{}_b", l), torch::zeros({widths[l]}));
    in = widths[l];
  }
  const int64_t flat = in * side * side;
  // (flat x dim) so the forward pass is one addmm without a transpose
  add("out_w", he_normal({flat, config.dim}, flat, rng) / std::sqrt(2.0));
  add("out_b", torch::zeros({config.dim}));
  module.register_buffer("mean_frame", torch::zeros({3, size, size}));
  module.define(kForward);
  return module;
}

int fitted_feature_side(int size) {
  int side = size;
  for (const Conv& c : kConvs) side = side < c.kernel ? 0 : (side - c.kernel) / c.stride + 1;
  return side;
}

void set_mean_frame(torch::jit::Module& module, const torch::Tensor& mean) {
  module.setattr("mean_frame", mean);
}

std::vector<torch::Tensor> network_parameters(const torch::jit::Module& module) {
  std::vector<torch::Tensor> out;
  for (const auto& p : module.parameters()) out.push_back(p);
  return out;
}

torch::Tensor run_network(torch::jit::Module& module, const torch::Tensor& frames) {
  return module.forward({frames}).toTensor();
}

}  // namespace lagea::encoders

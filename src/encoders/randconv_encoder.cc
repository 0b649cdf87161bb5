// `randconv`: a convolutional network with fixed random weights (He-normal from lagea::Rng, no
// training): a 4x4 stride-4 patch projection, then 3x3 stride-2 ReLU convolutions, the final map
// averaged to pool x pool cells (coarse layout). Random ReLU features respond to local structure
// (edges, blobs, where the arm is). Batched in libtorch.
#include <torch/script.h>

#include "core/error.h"
#include "core/rng.h"
#include "encoders/image_backends.h"

namespace lagea::encoders {
namespace {

constexpr int kPatch = 4;  // side and stride of the first layer's patches

int randconv_dim(const RandConvConfig& c) {
  validate(c.preprocess);
  if (c.layers < 1 || c.layers > 6 || c.channels < 1 || c.channels > 512 || c.pool < 1 ||
      c.pool > 16) {
    fail("randconv layers {} / channels {} / pool {} out of range (expected 1..6, 1..512, 1..16)",
         c.layers, c.channels, c.pool);
  }
  return c.channels * c.pool * c.pool;
}

class RandConvEncoder final : public ImageEncoder {
 public:
  RandConvEncoder(const RandConvConfig& config, int batch)
      : ImageEncoder("randconv", randconv_dim(config), batch), config_(config) {
    // weights from our own Rng, not torch's global generator, so they depend on the seed only
    Rng rng(static_cast<uint64_t>(config.seed));
    int in = 3;
    for (int l = 0; l < config.layers; ++l) {
      const int k = l == 0 ? kPatch : 3;
      auto w = torch::empty({config.channels, in, k, k});
      const double stddev = std::sqrt(2.0 / (in * k * k));
      float* p = w.data_ptr<float>();
      for (int64_t k = 0; k < w.numel(); ++k) p[k] = static_cast<float>(rng.normal(0, stddev));
      weights_.push_back(w);
      in = config.channels;
    }
  }

 private:
  void encode_batch(std::span<const render::Image> frames, float* out) override {
    c10::InferenceMode guard;
    const int64_t n = static_cast<int64_t>(frames.size()), s = config_.preprocess.size;
    auto x = torch::empty({n, 3, s, s});
    preprocess(frames, config_.preprocess, x.data_ptr<float>());
    // a patch projection first: a 3-channel 3x3 convolution is oneDNN's slow case (~10x)
    x = torch::relu(torch::conv2d(x, weights_[0], {}, /*stride=*/kPatch));
    for (size_t l = 1; l < weights_.size(); ++l) {
      x = torch::relu(torch::conv2d(x, weights_[l], {}, /*stride=*/2, /*padding=*/1));
    }
    x = torch::adaptive_avg_pool2d(x, {config_.pool, config_.pool}).reshape({n, dim()});
    // ReLU features are all positive: centring makes the cosine a correlation of features
    if (config_.centre) x = x - x.mean(1, /*keepdim=*/true);
    std::memcpy(out, x.contiguous().data_ptr<float>(), sizeof(float) * n * dim());
  }

  RandConvConfig config_;
  std::vector<torch::Tensor> weights_;  // (channels x in x k x k) per layer, k = 4 then 3
};

}  // namespace

std::unique_ptr<ImageEncoder> make_randconv_encoder(const RandConvConfig& config, int batch) {
  return std::make_unique<RandConvEncoder>(config, batch);
}

}  // namespace lagea::encoders

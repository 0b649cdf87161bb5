// `pixels`: the preprocessed frame itself, flattened (3 x size x size). With centring, the cosine
// of two frames is the correlation of their pixels, which ignores a shared brightness offset.
#include <numeric>

#include "encoders/image_backends.h"

namespace lagea::encoders {
namespace {

int pixels_dim(const PreprocessConfig& preprocess) {
  validate(preprocess);
  return 3 * preprocess.size * preprocess.size;
}

class PixelsEncoder final : public ImageEncoder {
 public:
  PixelsEncoder(const PixelsConfig& config, int batch)
      : ImageEncoder("pixels", pixels_dim(config.preprocess), batch), config_(config) {}

 private:
  void encode_batch(std::span<const render::Image> frames, float* out) override {
    preprocess(frames, config_.preprocess, out);
    if (!config_.centre) return;
    for (size_t i = 0; i < frames.size(); ++i) {
      float* row = out + i * dim();
      const double mean = std::accumulate(row, row + dim(), 0.0) / dim();
      for (int k = 0; k < dim(); ++k) row[k] -= static_cast<float>(mean);
    }
  }

  PixelsConfig config_;
};

}  // namespace

std::unique_ptr<ImageEncoder> make_pixels_encoder(const PixelsConfig& config, int batch) {
  return std::make_unique<PixelsEncoder>(config, batch);
}

}  // namespace lagea::encoders

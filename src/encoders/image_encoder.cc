#include "encoders/image_encoder.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "encoders/image_backends.h"

namespace lagea::encoders {

double cosine(std::span<const float> a, std::span<const float> b) {
  LAGEA_CHECK(a.size() == b.size());
  double dot = 0, na = 0, nb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    dot += static_cast<double>(a[i]) * b[i];
    na += static_cast<double>(a[i]) * a[i];
    nb += static_cast<double>(b[i]) * b[i];
  }
  if (na == 0 || nb == 0) return 0.0;
  return dot / std::sqrt(na * nb);
}

ImageEncoder::ImageEncoder(std::string spec, int dim, int batch)
    : spec_(std::move(spec)), dim_(dim), batch_(batch) {
  if (batch < 1) fail("image encoder batch {} is invalid (expected >= 1 frames)", batch);
}

Embeddings ImageEncoder::encode(std::span<const render::Image> frames) {
  Embeddings out(static_cast<int>(frames.size()), dim_);
  for (size_t start = 0; start < frames.size(); start += batch_) {
    const size_t count = std::min(frames.size() - start, static_cast<size_t>(batch_));
    encode_batch(frames.subspan(start, count), out.values.data() + start * dim_);
  }
  return out;
}

std::unique_ptr<ImageEncoder> make_image_encoder(const ImageEncoderConfig& config) {
  const std::string& spec = config.spec;
  if (spec == "pixels") return make_pixels_encoder(config.pixels, config.batch);
  if (spec == "randconv") return make_randconv_encoder(config.randconv, config.batch);
  if (spec == "histogram") return make_histogram_encoder(config.histogram, config.batch);
  const std::string prefix = "torchscript:";
  if (spec.starts_with(prefix) && spec.size() > prefix.size()) {
    return make_torchscript_image_encoder(spec.substr(prefix.size()), config.torchscript,
                                          config.batch);
  }
  const std::string fitted = "fitted:";
  if (spec.starts_with(fitted) && spec.size() > fitted.size()) {
    return make_fitted_image_encoder(spec.substr(fitted.size()), config.batch);
  }
  fail(
      "image encoder spec '{}' is unknown (expected pixels, randconv, histogram, "
      "torchscript:FILE or fitted:FILE)",
      spec);
}

}  // namespace lagea::encoders

// Image encoders: a batch of RGB frames -> one float vector per frame (batch x dim). A backend is
// chosen by a spec string; its preprocessing (crop, resize, normalise) is part of its config.
//
//   pixels             normalised downsampled pixels (weightless)
//   randconv           a fixed, seeded random convolutional feature network (weightless, libtorch)
//   histogram          spatial colour histograms + gradient-orientation histograms (weightless)
//   torchscript:FILE   a TorchScript module, e.g. LIV's or CLIP's image tower (tools/)
//   fitted:FILE        a CNN `lagea fit-encoder` fitted on scripted-expert videos (fit_encoder.h)
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "core/bounds.h"
#include "encoders/embeddings.h"
#include "encoders/preprocess.h"
#include "render/image.h"

namespace lagea::encoders {

struct PixelsConfig {
  PreprocessConfig preprocess{.crop = "none", .size = 16, .normalise = "clip"};
  bool centre = true;

  template <class V>
  void visit(V& v) {
    v.section("preprocess", preprocess);
    v("centre", centre, "subtract each vector's mean: cosine becomes pixel correlation");
  }
};

struct RandConvConfig {
  PreprocessConfig preprocess{.crop = "none", .size = 84, .normalise = "clip"};
  int layers = 3;
  int channels = 32;
  int pool = 4;
  bool centre = true;
  int64_t seed = 1;

  template <class V>
  void visit(V& v) {
    v.section("preprocess", preprocess);
    v("layers", layers, "a 4x4/4 patch layer, then 3x3 stride-2 convolutions", at_least(1));
    v("channels", channels, "channels per layer; 32 keeps 84-px frames near 0.1 ms each",
      at_least(1));
    v("pool", pool, "final map averaged to pool x pool cells, keeping coarse layout", at_least(1));
    v("centre", centre, "subtract each vector's mean: ReLU features share a positive part");
    v("seed", seed, "weight seed, fixed so embeddings compare across runs", any_value());
  }
};

struct HistogramConfig {
  PreprocessConfig preprocess{.crop = "none", .size = 64, .normalise = "unit"};
  int grid = 2;
  int colour_bins = 4;
  int orientation_bins = 8;

  template <class V>
  void visit(V& v) {
    v.section("preprocess", preprocess);
    v("grid", grid, "grid x grid cells with their own histograms (coarse layout)", at_least(1));
    v("colour_bins", colour_bins, "bins per channel of the joint RGB histogram", at_least(1));
    v("orientation_bins", orientation_bins, "gradient-orientation bins (edges, shapes)",
      at_least(1));
  }
};

struct TorchScriptImageConfig {
  PreprocessConfig preprocess{.crop = "centre", .size = 224, .normalise = "clip"};  // LIV's

  template <class V>
  void visit(V& v) {
    v.section("preprocess", preprocess);
  }
};

struct ImageEncoderConfig {
  std::string spec = "pixels";
  int batch = 64;
  PixelsConfig pixels;
  RandConvConfig randconv;
  HistogramConfig histogram;
  TorchScriptImageConfig torchscript;

  template <class V>
  void visit(V& v) {
    v("spec", spec,
      "pixels|randconv|histogram|torchscript:FILE|fitted:FILE (see docs/encoders.md)");
    v("batch", batch, "frames per forward pass; bounds activation memory", at_least(1));
    v.section("pixels", pixels);
    v.section("randconv", randconv);
    v.section("histogram", histogram);
    v.section("torchscript", torchscript);
  }
};

class ImageEncoder {
 public:
  virtual ~ImageEncoder() = default;

  // The spec this encoder was made from and the length of its vectors.
  const std::string& spec() const { return spec_; }
  int dim() const { return dim_; }

  // (frames.size() x dim), in chunks of at most `batch` frames per forward pass.
  Embeddings encode(std::span<const render::Image> frames);
  Embeddings encode(const render::Image& frame) { return encode(std::span(&frame, 1)); }

 protected:
  ImageEncoder(std::string spec, int dim, int batch);
  // Fills (frames.size() x dim) floats at `out`; frames.size() <= batch.
  virtual void encode_batch(std::span<const render::Image> frames, float* out) = 0;
  void set_dim(int dim) { dim_ = dim; }

 private:
  std::string spec_;
  int dim_;
  int batch_;
};

// Throws lagea::Error for an unknown spec, a bad config value or an unloadable model file.
std::unique_ptr<ImageEncoder> make_image_encoder(const ImageEncoderConfig& config);

}  // namespace lagea::encoders

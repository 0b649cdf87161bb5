// Frame preprocessing shared by every image backend: centre crop, antialiased resize to a square,
// normalisation, written as float planes (batch x 3 x size x size) ready for a network.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "render/image.h"

namespace lagea::encoders {

struct PreprocessConfig {
  std::string crop = "centre";
  int size = 224;
  std::string normalise = "clip";

  template <class V>
  void visit(V& v) {
    v.choice("crop", crop, {"centre", "none"}, "centre: largest centred square, as CLIP/LIV");
    v("size", size, "output side in pixels after resizing", within(8, 2048));
    v.choice("normalise", normalise, {"clip", "unit"}, "clip: CLIP mean/std; unit: x/255");
  }
};

// Throws lagea::Error for a size outside 1..1024 or a frame whose buffer does not match its size.
void validate(const PreprocessConfig& config);

// Writes (frames.size() x 3 x size x size) floats to `out`, channel planes in RGB order.
void preprocess(std::span<const render::Image> frames, const PreprocessConfig& config, float* out);
std::vector<float> preprocess(std::span<const render::Image> frames,
                              const PreprocessConfig& config);

}  // namespace lagea::encoders

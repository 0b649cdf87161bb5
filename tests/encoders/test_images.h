// Synthetic frames for encoder tests: a scene-like background with a coloured square ("object")
// whose position can be moved, so tests can ask whether an encoder sees small changes.
#pragma once

#include <cstdint>

#include "render/image.h"

namespace lagea::encoders::testing {

inline render::Image solid(int width, int height, uint8_t r, uint8_t g, uint8_t b) {
  render::Image image{width, height, {}};
  for (int i = 0; i < width * height; ++i) image.rgb.insert(image.rgb.end(), {r, g, b});
  return image;
}

// A vertical grey gradient with a red square of side `side` whose top-left corner is (x, y).
inline render::Image scene(int size, int x, int y, int side) {
  render::Image image{size, size, std::vector<uint8_t>(size * size * 3)};
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      uint8_t* p = image.rgb.data() + 3 * (row * size + col);
      const bool inside = col >= x && col < x + side && row >= y && row < y + side;
      const auto grey = static_cast<uint8_t>(60 + 120 * row / size);
      p[0] = inside ? 220 : grey;
      p[1] = inside ? 30 : grey;
      p[2] = inside ? 40 : static_cast<uint8_t>(grey + 20);
    }
  }
  return image;
}

}  // namespace lagea::encoders::testing

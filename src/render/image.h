// RGB images and PNG files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lagea::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // (height x width x 3), rows top-down

  const uint8_t* pixel(int x, int y) const { return rgb.data() + 3 * (y * width + x); }
};

// Writes an 8-bit RGB PNG; throws lagea::Error if the file cannot be written.
void write_png(const Image& image, const std::string& path);
Image read_png(const std::string& path);
// The same PNG bytes in memory (for data URLs sent to a VLM); throws lagea::Error on failure.
std::vector<uint8_t> encode_png(const Image& image);

}  // namespace lagea::render

#include "render/image.h"

#include <png.h>

#include <cstdio>
#include <memory>

#include "core/error.h"

namespace lagea::render {

namespace {

// libpng's simplified-API descriptor of an 8-bit RGB image.
png_image rgb_descriptor(const Image& image) {
  LAGEA_CHECK(image.rgb.size() == static_cast<size_t>(image.width) * image.height * 3);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  return png;
}

}  // namespace

void write_png(const Image& image, const std::string& path) {
  png_image png = rgb_descriptor(image);
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr)) {
    fail("cannot write PNG '{}': {}", path, png.message);
  }
}

std::vector<uint8_t> encode_png(const Image& image) {
  png_image png = rgb_descriptor(image);
  // fast deflate: these bytes go straight onto the wire, encoding time matters more than size
  png.flags = PNG_IMAGE_FLAG_FAST;
  // first call sizes the buffer, second writes into it
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgb.data(), 0, nullptr)) {
    fail("cannot encode {}x{} PNG: {}", image.width, image.height, png.message);
  }
  std::vector<uint8_t> bytes(size);
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgb.data(), 0, nullptr)) {
    fail("cannot encode {}x{} PNG: {}", image.width, image.height, png.message);
  }
  bytes.resize(size);
  return bytes;
}

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    fail("cannot read PNG '{}': {}", path, png.message);
  }
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    fail("cannot decode PNG '{}': {}", path, png.message);
  }
  return image;
}

}  // namespace lagea::render

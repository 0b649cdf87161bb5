#include "env/video.h"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "core/error.h"

namespace lagea::env {
namespace {

// A fixed palette (6 red x 7 green x 6 blue levels) keeps frames consistent and needs no
// per-frame colour search; 252 of the 256 entries are used.
constexpr int kR = 6, kG = 7, kB = 6;

int level(uint8_t v, int levels) { return (v * (levels - 1) + 127) / 255; }

ColorMapObject* make_palette() {
  ColorMapObject* map = GifMakeMapObject(256, nullptr);
  if (!map) fail("cannot allocate a GIF palette");
  for (int i = 0; i < 256; ++i) map->Colors[i] = {0, 0, 0};
  for (int r = 0; r < kR; ++r) {
    for (int g = 0; g < kG; ++g) {
      for (int b = 0; b < kB; ++b) {
        map->Colors[(r * kG + g) * kB + b] = {static_cast<GifByteType>(r * 255 / (kR - 1)),
                                              static_cast<GifByteType>(g * 255 / (kG - 1)),
                                              static_cast<GifByteType>(b * 255 / (kB - 1))};
      }
    }
  }
  return map;
}

}  // namespace

GifWriter::GifWriter(const std::string& path, int width, int height, int delay_cs)
    : path_(path), width_(width), height_(height), delay_cs_(delay_cs) {
  // giflib's own open creates files readable by the owner only; a video is meant to be shared.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) fail("cannot create GIF '{}': {}", path, std::strerror(errno));
  int error = 0;
  gif_ = EGifOpenFileHandle(fd, &error);
  if (!gif_) {
    ::close(fd);
    fail("cannot create GIF '{}': {}", path, GifErrorString(error));
  }
  EGifSetGifVersion(gif_, true);
  ColorMapObject* palette = make_palette();
  const int ok = EGifPutScreenDesc(gif_, width, height, 8, 0, palette);
  GifFreeMapObject(palette);
  // Netscape extension: loop forever.
  static const GifByteType kNetscape[] = "NETSCAPE2.0";
  static const GifByteType kLoop[] = {1, 0, 0};
  if (ok == GIF_ERROR || EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif_, 11, kNetscape) == GIF_ERROR ||
      EGifPutExtensionBlock(gif_, 3, kLoop) == GIF_ERROR ||
      EGifPutExtensionTrailer(gif_) == GIF_ERROR) {
    fail("cannot write GIF header to '{}'", path);
  }
}

GifWriter::~GifWriter() {
  if (gif_) EGifCloseFile(gif_, nullptr);
}

void GifWriter::add(const render::Image& frame) {
  if (frame.width != width_ || frame.height != height_) {
    fail("GIF frame is {}x{} (expected {}x{})", frame.width, frame.height, width_, height_);
  }
  GraphicsControlBlock control{};
  control.DelayTime = delay_cs_;
  control.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  const size_t n = EGifGCBToExtension(&control, ext);
  if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext) == GIF_ERROR ||
      EGifPutImageDesc(gif_, 0, 0, width_, height_, false, nullptr) == GIF_ERROR) {
    fail("cannot write GIF frame {} to '{}'", frames_, path_);
  }
  std::vector<GifPixelType> row(width_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const uint8_t* p = frame.pixel(x, y);
      row[x] = static_cast<GifPixelType>((level(p[0], kR) * kG + level(p[1], kG)) * kB +
                                         level(p[2], kB));
    }
    if (EGifPutLine(gif_, row.data(), width_) == GIF_ERROR) {
      fail("cannot write GIF frame {} to '{}'", frames_, path_);
    }
  }
  ++frames_;
}

void GifWriter::close() {
  if (!gif_) return;
  int error = 0;
  const int ok = EGifCloseFile(gif_, &error);
  gif_ = nullptr;
  if (ok == GIF_ERROR) fail("cannot finish GIF '{}': {}", path_, GifErrorString(error));
}

}  // namespace lagea::env

// Animated GIF writing (giflib) for rollout videos a person can open anywhere.
#pragma once

#include <string>

#include "render/image.h"

struct GifFileType;

namespace lagea::env {

class GifWriter {
 public:
  // `delay_cs`: time per frame in hundredths of a second. Throws lagea::Error if the file cannot
  // be created.
  GifWriter(const std::string& path, int width, int height, int delay_cs = 4);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  // Appends a frame of the writer's size (colours quantised to a fixed 6x7x6 cube).
  void add(const render::Image& frame);
  // Finishes the file; throws lagea::Error on a write failure. The destructor closes silently.
  void close();

  int frames() const { return frames_; }

 private:
  std::string path_;
  int width_, height_, delay_cs_;
  int frames_ = 0;
  GifFileType* gif_ = nullptr;
};

}  // namespace lagea::env

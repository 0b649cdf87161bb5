#include "encoders/preprocess.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace lagea::encoders {
namespace {

// CLIP's normalisation constants (also LIV's, which fine-tunes CLIP's ResNet-50).
constexpr float kClipMean[3] = {0.48145466f, 0.4578275f, 0.40821073f};
constexpr float kClipStd[3] = {0.26862954f, 0.26130258f, 0.27577711f};

// The source pixels and weights that make one output pixel along one axis.
struct Taps {
  int first = 0;
  std::vector<float> weights;
};

// Triangle (bilinear) filter whose support widens with the downscale factor, so shrinking a
// 256-px frame to 16 px averages every source pixel instead of sampling a few (no aliasing).
std::vector<Taps> resample_taps(int in_offset, int in_len, int out_len) {
  const double scale = static_cast<double>(in_len) / out_len;
  const double support = std::max(1.0, scale);
  std::vector<Taps> taps(out_len);
  for (int i = 0; i < out_len; ++i) {
    const double centre = in_offset + (i + 0.5) * scale;
    const int lo = std::max(in_offset, static_cast<int>(std::floor(centre - support)));
    const int hi = std::min(in_offset + in_len, static_cast<int>(std::ceil(centre + support)));
    Taps& t = taps[i];
    t.first = lo;
    double sum = 0;
    for (int j = lo; j < hi; ++j) {
      const double w = std::max(0.0, 1.0 - std::abs(j + 0.5 - centre) / support);
      t.weights.push_back(static_cast<float>(w));
      sum += w;
    }
    for (float& w : t.weights) w = static_cast<float>(w / sum);
  }
  return taps;
}

void check_frame(const render::Image& frame, size_t index) {
  if (frame.width < 1 || frame.height < 1 ||
      frame.rgb.size() != static_cast<size_t>(frame.width) * frame.height * 3) {
    fail(
        "frame {} of the batch is {}x{} with {} bytes (expected width*height*3 bytes, both "
        "sides >= 1)",
        index, frame.width, frame.height, frame.rgb.size());
  }
}

float normalised(float sum, int channel, bool clip) {
  const float unit = sum / 255.0f;
  return clip ? (unit - kClipMean[channel]) / kClipStd[channel] : unit;
}

// A crop of the output's size: the filter's taps are {0, 1, 0}, so the resampled value is the
// pixel itself, exactly; copying it skips the two passes (a fifth of fit-encoder's time).
void copy_one(const render::Image& frame, int x0, int y0, int s, bool clip, float* out) {
  const size_t plane = static_cast<size_t>(s) * s;
  for (int y = 0; y < s; ++y) {
    for (int x = 0; x < s; ++x) {
      const uint8_t* p = frame.pixel(x0 + x, y0 + y);
      for (int c = 0; c < 3; ++c) {
        out[c * plane + static_cast<size_t>(y) * s + x] = normalised(p[c], c, clip);
      }
    }
  }
}

// Resizes one frame's crop into (3 x size x size) floats at `out`, normalised.
void preprocess_one(const render::Image& frame, const PreprocessConfig& config, float* out) {
  int x0 = 0, y0 = 0, w = frame.width, h = frame.height;
  if (config.crop == "centre") {
    const int side = std::min(w, h);
    x0 = (w - side) / 2;
    y0 = (h - side) / 2;
    w = h = side;
  }
  const int s = config.size;
  const bool clip = config.normalise == "clip";
  if (w == s && h == s) {
    copy_one(frame, x0, y0, s, clip, out);
    return;
  }
  const auto cols = resample_taps(x0, w, s);
  const auto rows = resample_taps(y0, h, s);
  // horizontal pass over the crop's rows: (h x s x 3)
  std::vector<float> wide(static_cast<size_t>(h) * s * 3, 0.0f);
  for (int y = 0; y < h; ++y) {
    for (int ox = 0; ox < s; ++ox) {
      float* dst = &wide[(static_cast<size_t>(y) * s + ox) * 3];
      const Taps& t = cols[ox];
      for (size_t k = 0; k < t.weights.size(); ++k) {
        const uint8_t* p = frame.pixel(t.first + static_cast<int>(k), y0 + y);
        for (int c = 0; c < 3; ++c) dst[c] += t.weights[k] * p[c];
      }
    }
  }
  // vertical pass and normalisation into channel planes
  const size_t plane = static_cast<size_t>(s) * s;
  for (int oy = 0; oy < s; ++oy) {
    const Taps& t = rows[oy];
    for (int ox = 0; ox < s; ++ox) {
      float acc[3] = {0, 0, 0};
      for (size_t k = 0; k < t.weights.size(); ++k) {
        const float* src = &wide[(static_cast<size_t>(t.first - y0 + k) * s + ox) * 3];
        for (int c = 0; c < 3; ++c) acc[c] += t.weights[k] * src[c];
      }
      for (int c = 0; c < 3; ++c) {
        out[c * plane + static_cast<size_t>(oy) * s + ox] = normalised(acc[c], c, clip);
      }
    }
  }
}

}  // namespace

void validate(const PreprocessConfig& config) {
  if (config.size < 1 || config.size > 1024) {
    fail("preprocess size {} is out of range (expected 1..1024 pixels)", config.size);
  }
  if (config.crop != "centre" && config.crop != "none") {
    fail("preprocess crop '{}' is not one of centre|none", config.crop);
  }
  if (config.normalise != "clip" && config.normalise != "unit") {
    fail("preprocess normalise '{}' is not one of clip|unit", config.normalise);
  }
}

void preprocess(std::span<const render::Image> frames, const PreprocessConfig& config, float* out) {
  validate(config);
  const size_t per_frame = 3 * static_cast<size_t>(config.size) * config.size;
  for (size_t i = 0; i < frames.size(); ++i) {
    check_frame(frames[i], i);
    preprocess_one(frames[i], config, out + i * per_frame);
  }
}

std::vector<float> preprocess(std::span<const render::Image> frames,
                              const PreprocessConfig& config) {
  validate(config);
  std::vector<float> out(frames.size() * 3 * static_cast<size_t>(config.size) * config.size);
  preprocess(frames, config, out.data());
  return out;
}

}  // namespace lagea::encoders

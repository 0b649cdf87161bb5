// `histogram`: per grid cell, a joint RGB colour histogram (where things of each colour are) and
// a magnitude-weighted gradient-orientation histogram (edges: arm and object outlines). Square
// roots of the normalised counts make the cosine the Bhattacharyya affinity of two histograms.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "encoders/image_backends.h"

namespace lagea::encoders {
namespace {

int histogram_dim(const HistogramConfig& c) {
  validate(c.preprocess);
  if (c.preprocess.normalise != "unit") {
    fail("histogram.preprocess.normalise is '{}' (expected unit: bins cover 0..1)",
         c.preprocess.normalise);
  }
  if (c.grid < 1 || c.grid > c.preprocess.size || c.colour_bins < 1 || c.colour_bins > 16 ||
      c.orientation_bins < 1 || c.orientation_bins > 64) {
    fail(
        "histogram grid {} / colour_bins {} / orientation_bins {} out of range (expected "
        "1..size, 1..16, 1..64)",
        c.grid, c.colour_bins, c.orientation_bins);
  }
  return c.grid * c.grid * (c.colour_bins * c.colour_bins * c.colour_bins + c.orientation_bins);
}

class HistogramEncoder final : public ImageEncoder {
 public:
  HistogramEncoder(const HistogramConfig& config, int batch)
      : ImageEncoder("histogram", histogram_dim(config), batch), config_(config) {}

 private:
  void encode_batch(std::span<const render::Image> frames, float* out) override {
    const int s = config_.preprocess.size;
    std::vector<float> planes(frames.size() * 3 * s * s);
    preprocess(frames, config_.preprocess, planes.data());
    for (size_t i = 0; i < frames.size(); ++i) {
      std::fill(out + i * dim(), out + (i + 1) * dim(), 0.0f);
      histogram_one(planes.data() + i * 3 * s * s, out + i * dim());
    }
  }

  // planes: (3 x s x s) in 0..1; out: grid^2 cells of (colour bins, orientation bins).
  void histogram_one(const float* planes, float* out) const {
    const int s = config_.preprocess.size, g = config_.grid, b = config_.colour_bins;
    const int colours = b * b * b, cell_dim = colours + config_.orientation_bins;
    const float* r = planes;
    const float* gr = planes + s * s;
    const float* bl = planes + 2 * s * s;
    auto bin = [b](float v) { return std::clamp(static_cast<int>(v * b), 0, b - 1); };
    auto grey = [&](int x, int y) {
      const int k = y * s + x;
      return (r[k] + gr[k] + bl[k]) / 3.0f;
    };
    for (int y = 0; y < s; ++y) {
      for (int x = 0; x < s; ++x) {
        float* cell = out + ((y * g / s) * g + (x * g / s)) * cell_dim;
        const int k = y * s + x;
        cell[(bin(r[k]) * b + bin(gr[k])) * b + bin(bl[k])] += 1.0f;
        // central differences, clamped at the border
        const float dx = grey(std::min(x + 1, s - 1), y) - grey(std::max(x - 1, 0), y);
        const float dy = grey(x, std::min(y + 1, s - 1)) - grey(x, std::max(y - 1, 0));
        const float magnitude = std::hypot(dx, dy);
        if (magnitude == 0.0f) continue;
        // unsigned orientation in [0, pi): an edge looks the same from either side
        double angle = std::atan2(dy, dx);
        if (angle < 0) angle += std::numbers::pi;
        const int o =
            std::min(static_cast<int>(angle / std::numbers::pi * config_.orientation_bins),
                     config_.orientation_bins - 1);
        cell[colours + o] += magnitude;
      }
    }
    for (int c = 0; c < g * g; ++c) {
      normalise_sqrt(out + c * cell_dim, colours);
      normalise_sqrt(out + c * cell_dim + colours, config_.orientation_bins);
    }
  }

  // Divides by the total and takes square roots (Hellinger embedding); an empty histogram stays 0.
  static void normalise_sqrt(float* h, int n) {
    double total = 0;
    for (int i = 0; i < n; ++i) total += h[i];
    if (total <= 0) return;
    for (int i = 0; i < n; ++i) h[i] = static_cast<float>(std::sqrt(h[i] / total));
  }

  HistogramConfig config_;
};

}  // namespace

std::unique_ptr<ImageEncoder> make_histogram_encoder(const HistogramConfig& config, int batch) {
  return std::make_unique<HistogramEncoder>(config, batch);
}

}  // namespace lagea::encoders

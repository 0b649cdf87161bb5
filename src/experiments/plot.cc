#include "experiments/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <numeric>
#include <string_view>

#include "experiments/run_dir.h"
#include "render/image.h"

namespace lagea::experiments {
namespace {

using Color = std::array<uint8_t, 3>;
constexpr Color kBlue{31, 119, 180}, kOrange{255, 127, 14}, kGrey{150, 150, 150},
    kGrid{225, 225, 225}, kBlack{0, 0, 0};
constexpr int kWidth = 640, kHeight = 400, kLeft = 48, kRight = 16, kTop = 16, kBottom = 32;

// 3x5 glyphs for axis labels, rows top-down.
std::string_view glyph(char c) {
  switch (c) {
    case '0':
      return "111101101101111";
    case '1':
      return "010110010010111";
    case '2':
      return "111001111100111";
    case '3':
      return "111001111001111";
    case '4':
      return "101101111001001";
    case '5':
      return "111100111001111";
    case '6':
      return "111100111101111";
    case '7':
      return "111001001001001";
    case '8':
      return "111101111101111";
    case '9':
      return "111101111001111";
    case '.':
      return "000000000000010";
    case 'k':
      return "100101110101101";
    case 'M':
      return "101111111101101";
    default:
      return "000000000000000";
  }
}

class Canvas {
 public:
  Canvas() : image_{kWidth, kHeight, std::vector<uint8_t>(kWidth * kHeight * 3, 255)} {}

  void dot(int x, int y, Color c, int size = 1) {
    for (int dy = 0; dy < size; ++dy) {
      for (int dx = 0; dx < size; ++dx) {
        int px = x + dx, py = y + dy;
        if (px < 0 || py < 0 || px >= kWidth || py >= kHeight) continue;
        std::copy(c.begin(), c.end(), image_.rgb.begin() + 3 * (py * kWidth + px));
      }
    }
  }
  // Straight line by uniform sampling: enough for a chart, no special cases.
  void line(double x0, double y0, double x1, double y1, Color c, int size = 1) {
    int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      double t = static_cast<double>(i) / n;
      dot(static_cast<int>(std::lround(x0 + t * (x1 - x0))),
          static_cast<int>(std::lround(y0 + t * (y1 - y0))), c, size);
    }
  }
  // Text at scale 2 (6x10 pixels per glyph), right-aligned to x if `right`.
  void text(int x, int y, const std::string& s, bool right = false) {
    if (right) x -= 8 * static_cast<int>(s.size());
    for (char ch : s) {
      auto g = glyph(ch);
      for (int i = 0; i < 15; ++i) {
        if (g[i] == '1') dot(x + 2 * (i % 3), y + 2 * (i / 3), kBlack, 2);
      }
      x += 8;
    }
  }
  const render::Image& image() const { return image_; }

 private:
  render::Image image_;
};

std::string step_label(double step) {
  if (step >= 1e6) return fmt::format("{:g}M", step / 1e6);
  if (step >= 1e3) return fmt::format("{:g}k", step / 1e3);
  return fmt::format("{:g}", step);
}

struct Axes {
  double max_step;
  double x(double step) const { return kLeft + step / max_step * (kWidth - kLeft - kRight); }
  double y(double value) const { return kTop + (1 - value) * (kHeight - kTop - kBottom); }
};

void draw_frame(Canvas& c, const Axes& a) {
  for (double v : {0.0, 0.25, 0.5, 0.75, 1.0})
    c.line(a.x(0), a.y(v), a.x(a.max_step), a.y(v), kGrid);
  c.line(a.x(0), a.y(0), a.x(a.max_step), a.y(0), kBlack);
  c.line(a.x(0), a.y(0), a.x(0), a.y(1), kBlack);
  c.text(kLeft - 6, static_cast<int>(a.y(1)) - 5, "1", true);
  c.text(kLeft - 6, static_cast<int>(a.y(0.5)) - 5, "0.5", true);
  c.text(kLeft - 6, static_cast<int>(a.y(0)) - 5, "0", true);
  for (double f : {0.0, 0.5, 1.0}) {
    std::string label = step_label(f * a.max_step);
    int x = static_cast<int>(a.x(f * a.max_step)) - 4 * static_cast<int>(label.size());
    c.text(std::clamp(x, 0, kWidth - 8 * static_cast<int>(label.size())), kHeight - kBottom + 8,
           label);
  }
}

void draw_series(Canvas& c, const Axes& a, const std::vector<double>& steps,
                 const std::vector<double>& values, Color color, int size) {
  for (size_t i = 1; i < steps.size(); ++i) {
    c.line(a.x(steps[i - 1]), a.y(values[i - 1]), a.x(steps[i]), a.y(values[i]), color, size);
  }
  if (steps.size() == 1)
    c.dot(static_cast<int>(a.x(steps[0])), static_cast<int>(a.y(values[0])), color, 4);
}

std::vector<double> column(const CsvTable& t, const std::string& name) {
  int i = t.column(name);
  std::vector<double> out;
  for (const auto& row : t.rows) out.push_back(row[i]);
  return out;
}

// Success rate over the last `window` episodes, at each episode.
std::vector<double> moving_mean(const std::vector<double>& v, size_t window) {
  std::vector<double> out;
  std::deque<double> recent;
  for (double x : v) {
    recent.push_back(x);
    if (recent.size() > window) recent.pop_front();
    out.push_back(std::accumulate(recent.begin(), recent.end(), 0.0) / recent.size());
  }
  return out;
}

}  // namespace

void plot_run(const std::filesystem::path& run_dir, const std::filesystem::path& png) {
  RunDir dir{run_dir};
  CsvTable eval = read_csv(dir.eval()), metrics = read_csv(dir.metrics());
  auto eval_steps = column(eval, "step"), train_steps = column(metrics, "step");
  double max_step = 1;
  for (const auto* s : {&eval_steps, &train_steps}) {
    if (!s->empty()) max_step = std::max(max_step, s->back());
  }
  Canvas canvas;
  Axes axes{max_step};
  draw_frame(canvas, axes);
  draw_series(canvas, axes, train_steps, moving_mean(column(metrics, "success"), 20), kGrey, 1);
  draw_series(canvas, axes, eval_steps, column(eval, "success_any"), kOrange, 2);
  draw_series(canvas, axes, eval_steps, column(eval, "success"), kBlue, 2);
  render::write_png(canvas.image(), png.string());
}

}  // namespace lagea::experiments

#include "experiments/trajectory_strip.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "env/goal_image.h"
#include "experiments/gnuplot.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

// The expert's first success step on `seed` (-1: none within the horizon).
int first_success(const env::EnvConfig& config, uint64_t seed) {
  env::Environment env(config);
  env::Step step = env.reset(seed);
  for (int t = 1; t <= env.horizon() && !step.truncated; ++t) {
    step = env.step(env.expert_action());
    if (step.info.success) return t;
  }
  return -1;
}

// The episode replayed (the expert and the env are deterministic for a seed), rendered at each
// of `s.steps`.
void render_frames(const env::EnvConfig& config, const StripOptions& o, TaskStrip& s) {
  env::Environment env(config);
  env.reset(s.seed);
  std::vector<render::Image> frames;
  for (int t = 0; t <= s.success_step; ++t) {
    if (t > 0) env.step(env.expert_action());
    if (std::find(s.steps.begin(), s.steps.end(), t) != s.steps.end()) {
      frames.push_back(env.render(o.camera, o.size, o.size));
    }
  }
  s.image = env::tile(frames, static_cast<int>(frames.size()));
}

}  // namespace

TaskStrip expert_strip(const env::EnvConfig& config, const StripOptions& o) {
  if (o.frames < 2) fail("a trajectory strip needs at least 2 frames (got {})", o.frames);
  TaskStrip s{config.task};
  for (int i = 0; i < o.tries && s.success_step < 0; ++i) {
    s.seed = static_cast<uint64_t>(config.seed) + i;
    s.success_step = first_success(config, s.seed);
  }
  if (s.success_step < 0) return s;
  for (int i = 0; i < o.frames; ++i) {
    int t = static_cast<int>(std::lround(double(i) * s.success_step / (o.frames - 1)));
    if (s.steps.empty() || t > s.steps.back()) s.steps.push_back(t);  // a short episode: fewer
  }
  render_frames(config, o, s);
  return s;
}

void write_trajectory_figure(const std::vector<TaskStrip>& strips, const fs::path& png) {
  std::vector<const TaskStrip*> rows;
  for (const auto& s : strips) {
    if (s.success_step > 0) rows.push_back(&s);
  }
  if (rows.empty()) fail("trajectory figure: no task has a successful episode");
  int width = 0, height = 0;
  for (const auto* s : rows) width = std::max(width, s->image.width), height = s->image.height;
  const int row_px = height + 40;  // the frames and the row's title
  std::string script = fmt::format(
      "set encoding utf8\nset terminal pngcairo size {},{} font 'sans,11' noenhanced\n"
      "set output {}\nset multiplot layout {},1\nunset xtics\nunset ytics\nunset border\n"
      "set lmargin 0\nset rmargin 0\nset bmargin 0\nset tmargin 2\n",
      width, row_px * static_cast<int>(rows.size()), gnuplot_quote(png.string()), rows.size());
  std::vector<std::unique_ptr<TempFile>> pixels;  // kept until gnuplot has read them
  for (const auto* s : rows) {
    pixels.push_back(
        std::make_unique<TempFile>(".rgb", std::string(s->image.rgb.begin(), s->image.rgb.end())));
    script += fmt::format(
        "set title {}\nset xrange [0:{}]\nset yrange [0:{}]\nset size ratio -1\n"
        "plot {} binary array=({},{}) flipy format='%uchar' with rgbimage notitle\n",
        gnuplot_quote(fmt::format("{}: scripted expert, seed {}, first success at step {}", s->task,
                                  s->seed, s->success_step)),
        width, s->image.height, gnuplot_quote(pixels.back()->path().string()), s->image.width,
        s->image.height);
  }
  run_gnuplot(script + "unset multiplot\n");
}

}  // namespace lagea::experiments

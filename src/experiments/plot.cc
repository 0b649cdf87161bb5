#include "experiments/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "core/error.h"
#include "experiments/gnuplot.h"
#include "experiments/run_config.h"
#include "experiments/scalar_tags.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;
using enum CsvLogKind;

struct Series {
  CsvLogKind log;
  const char* column;
  const char* label;
  bool right_axis = false;  // a quantity of another scale than the panel's first
};

struct Panel {
  const char* title;
  const char* ylabel;
  std::vector<Series> series;
  const char* y2label = "";
  const char* yrange = "[*:*]";
};

const std::vector<Panel>& panels() {
  static const std::vector<Panel> table = {
      {"Success",
       "success rate",
       {{eval, "success", "eval, final step"},
        {eval, "success_any", "eval, any step"},
        {metrics, "success", "training episodes, final step"}},
       "",
       "[-0.02:1.02]"},
      {"Task progress",
       "the task's dense progress, 0..1",
       {{eval, "task_progress", "eval, episode mean"},
        {eval, "task_progress_final", "eval, final step"}},
       "",
       "[-0.02:1.02]"},
      {"Return",
       "episode return",
       {{metrics, "return", "training episodes"}, {eval, "return", "eval (mean)"}}},
      {"Shaped reward components",
       "mean over the episode's updates",
       {{metrics, "r_goal", "r_goal (goal delta)"},
        {metrics, "r_fb", "r_fb (feedback delta)"},
        {metrics, "r_tilde", "r~ (fused)"},
        {metrics, "vlm_score", "VLM score"},
        {metrics, "reward_mean", "reward SAC trains on"}}},
      {"Coefficients",
       "value",
       {{metrics, "rho", "ρ"},
        {metrics, "alpha_fb", "α_fb"},
        {metrics, "success_ema", "success EMA"},
        {metrics, "alpha", "SAC temperature α"}}},
      {"Alignment losses",
       "loss",
       {{metrics, "loss_bce", "BCE"},
        {metrics, "loss_nce", "InfoNCE"},
        {metrics, "loss_sym", "L_sym"},
        {metrics, "loss_ranking", "ranking"}}},
      {"SAC losses",
       "critic loss",
       {{metrics, "critic_loss", "critic (Q) loss"},
        {metrics, "actor_loss", "actor loss (right axis)", true}},
       "actor loss"},
  };
  return table;
}

constexpr int kBins = 100;  // points per curve: smooths per-episode noise of long runs

struct RunData {
  CsvTable metrics, eval;
  std::string label;  // "task · method · seed N"
};

struct Point {
  double step, value;
};

std::string run_label(const fs::path& dir) {
  RunDir run{dir};
  if (!fs::exists(run.config())) return dir.filename().string();
  RunConfig c;
  configure(c, run.config().string(), {});
  return fmt::format("{} · {} · seed {}", c.env.task, method_label(c.train), c.env.seed);
}

// (step, value) of each row with a value; none if the log has no such column.
std::vector<Point> points(const CsvTable& t, const char* column) {
  auto it = std::find(t.header.begin(), t.header.end(), column);
  if (it == t.header.end()) return {};
  int i = static_cast<int>(it - t.header.begin()), step = t.column("step");
  std::vector<Point> out;
  for (const auto& row : t.rows) {
    if (!std::isnan(row[i])) out.push_back({row[step], row[i]});
  }
  return out;
}

// A curve: per bin of env steps, each run's mean, then their mean, min and max.
struct Curve {
  std::vector<double> x, y, lo, hi;
};

struct Bin {
  double x = 0, y = 0;
  int n = 0;
};

std::vector<Bin> bin_means(const std::vector<Point>& pts, double width) {
  std::vector<Bin> bins(kBins);
  for (const auto& p : pts) {
    Bin& b = bins[std::clamp(static_cast<int>(p.step / width), 0, kBins - 1)];
    b.x += p.step, b.y += p.value, ++b.n;
  }
  for (auto& b : bins) {
    if (b.n) b.x /= b.n, b.y /= b.n;
  }
  return bins;
}

Curve banded(const std::vector<std::vector<Point>>& runs, double max_step) {
  std::vector<std::vector<Bin>> per_run;
  for (const auto& pts : runs) per_run.push_back(bin_means(pts, max_step / kBins));
  Curve c;
  for (int i = 0; i < kBins; ++i) {
    double sx = 0, sy = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    int n = 0;
    for (const auto& bins : per_run) {
      const Bin& b = bins[i];
      if (!b.n) continue;
      sx += b.x, sy += b.y, lo = std::min(lo, b.y), hi = std::max(hi, b.y), ++n;
    }
    if (!n) continue;
    c.x.push_back(sx / n), c.y.push_back(sy / n), c.lo.push_back(lo), c.hi.push_back(hi);
  }
  return c;
}

std::string datablock(const std::string& name, const Curve& c) {
  std::string out = fmt::format("${} << EOD\n", name);
  for (size_t i = 0; i < c.x.size(); ++i) {
    out += fmt::format("{} {} {} {}\n", c.x[i], c.y[i], c.lo[i], c.hi[i]);
  }
  return out + "EOD\n";
}

double max_step(const std::vector<RunData>& runs) {
  double m = 1;
  for (const auto& r : runs) {
    for (const auto* t : {&r.metrics, &r.eval}) {
      if (!t->rows.empty()) m = std::max(m, t->rows.back()[t->column("step")]);
    }
  }
  return m;
}

// A panel's curves as they are plotted: data block names with their series.
struct PlottedPanel {
  const Panel* panel;
  std::vector<std::pair<std::string, const Series*>> curves;
};

// The panels some run logged, and the data blocks of their curves.
std::vector<PlottedPanel> plotted_panels(const std::vector<RunData>& runs, double max_step,
                                         std::string& data) {
  std::vector<PlottedPanel> out;
  for (const Panel& panel : panels()) {
    PlottedPanel plotted{&panel, {}};
    for (const Series& s : panel.series) {
      std::vector<std::vector<Point>> per_run;
      for (const auto& r : runs)
        per_run.push_back(points(s.log == eval ? r.eval : r.metrics, s.column));
      Curve c = banded(per_run, max_step);
      if (c.x.empty()) continue;
      std::string name = fmt::format("d{}_{}", out.size(), plotted.curves.size());
      data += datablock(name, c);
      plotted.curves.emplace_back(name, &s);
    }
    if (!plotted.curves.empty()) out.push_back(std::move(plotted));
  }
  return out;
}

std::string panel_commands(const PlottedPanel& p, bool band, double max_step) {
  bool right = std::any_of(p.curves.begin(), p.curves.end(),
                           [](const auto& c) { return c.second->right_axis; });
  std::string out = fmt::format(
      "set title {}\nset xlabel 'env steps (thousands)'\nset ylabel {}\nset xrange [0:{}]\nset "
      "yrange {}\n",
      gnuplot_quote(p.panel->title), gnuplot_quote(p.panel->ylabel), max_step / 1000,
      p.panel->yrange);
  out += right ? fmt::format("set y2label {}\nset y2tics\nset ytics nomirror\n",
                             gnuplot_quote(p.panel->y2label))
               : "unset y2label\nunset y2tics\nset ytics mirror\n";
  std::vector<std::string> items;
  for (size_t i = 0; i < p.curves.size(); ++i) {
    const auto& [name, s] = p.curves[i];
    std::string color = gnuplot_quote(kGnuplotColors[i % kGnuplotColors.size()]);
    std::string axes = s->right_axis ? "x1y2" : "x1y1";
    if (band) {
      items.push_back(
          fmt::format("${} using ($1/1000):3:4 with filledcurves fc rgb {} fs transparent "
                      "solid 0.2 noborder axes {} notitle",
                      name, color, axes));
    }
    const char* style = s->log == eval ? "linespoints pt 7 ps 0.6" : "lines";
    items.push_back(fmt::format("${} using ($1/1000):2 with {} lw 2 lc rgb {} axes {} title {}",
                                name, style, color, axes, gnuplot_quote(s->label)));
  }
  return out + fmt::format("plot {}\n", fmt::join(items, ", \\\n     "));
}

std::string figure_title(const std::vector<RunData>& runs) {
  if (runs.size() == 1) return runs[0].label;
  std::set<std::string> labels;
  for (const auto& r : runs) labels.insert(r.label);
  return fmt::format("{} runs ({}): mean, band min–max over runs", runs.size(),
                     fmt::join(labels, "; "));
}

std::string curves_script(const std::vector<RunData>& runs, const fs::path& png,
                          const fs::path& svg) {
  double steps = max_step(runs);
  std::string data;
  std::vector<PlottedPanel> shown = plotted_panels(runs, steps, data);
  if (shown.empty()) fail("nothing to plot yet: the runs' metrics.csv and eval.csv have no rows");
  int rows = static_cast<int>((shown.size() + 1) / 2);
  std::string body = fmt::format(
      "set multiplot layout {},2 title {} font ',14'\nset grid\nset key top left opaque "
      "box\n",
      rows, gnuplot_quote(figure_title(runs)));
  for (const auto& p : shown) body += panel_commands(p, runs.size() > 1, steps);
  body += "unset multiplot\nunset output\n";
  std::string size = fmt::format("size 1400,{}", 60 + 400 * rows);
  return fmt::format(
      "set encoding utf8\n{}"
      "set terminal pngcairo {} font 'sans,11' noenhanced\nset output {}\n{}"
      "set terminal svg {} font 'sans,11' noenhanced background rgb 'white'\nset output {}\n{}",
      data, size, gnuplot_quote(png.string()), body, size, gnuplot_quote(svg.string()), body);
}

}  // namespace

void plot_runs(const std::vector<fs::path>& run_dirs, const fs::path& png, const fs::path& svg) {
  if (run_dirs.empty()) fail("no run directory to plot");
  std::vector<RunData> runs;
  for (const auto& dir : run_dirs) {
    RunDir run{dir};
    runs.push_back({read_csv(run.metrics()), read_csv(run.eval()), run_label(dir)});
  }
  run_gnuplot(curves_script(runs, png, svg));
}

void plot_finished_run(const RunDir& dir) {
  try {
    plot_runs({dir.root}, dir.curves_png(), dir.curves_svg());
  } catch (const Error& e) {
    fmt::print(stderr, "lagea: note: curves not drawn ({}); `lagea plot {}` draws them later\n",
               e.what(), dir.root.string());
  }
}

}  // namespace lagea::experiments

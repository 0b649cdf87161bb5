#include "experiments/report_figures.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "experiments/gnuplot.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

std::string color(size_t i) { return gnuplot_quote(kGnuplotColors[i % kGnuplotColors.size()]); }

std::string terminal(const fs::path& png, int width, int height) {
  return fmt::format(
      "set encoding utf8\nset terminal pngcairo size {},{} font 'sans,11' noenhanced\n"
      "set output {}\nset grid\n",
      width, height, gnuplot_quote(png.string()));
}

// "lo point hi" of an interval, scaled (gnuplot skips NaN points).
std::string columns(const Interval& i, double scale = 1) {
  return fmt::format("{} {} {}", scale * i.lo, scale * i.point, scale * i.hi);
}

// A data block of (x, lo, point, hi) rows.
std::string band_block(const std::string& name, const std::vector<double>& x,
                       const std::vector<Interval>& y, double x_scale) {
  std::string out = fmt::format("${} << EOD\n", name);
  for (size_t i = 0; i < x.size(); ++i)
    out += fmt::format("{} {}\n", x[i] * x_scale, columns(y[i]));
  return out + "EOD\n";
}

// The plot items of a band block: the CI band, then the curve over it in `style`.
std::string band_and_line(const std::string& name, size_t i, const std::string& title,
                          const char* style) {
  return fmt::format(
      "${0} using 1:2:4 with filledcurves fc rgb {1} fs transparent solid 0.2 noborder "
      "notitle, ${0} using 1:3 with {3} lw 2 lc rgb {1} title {2}",
      name, color(i), gnuplot_quote(title), style);
}

std::string aggregate_block(const std::string& name,
                            const std::vector<MethodAggregate>& aggregates) {
  std::string out = fmt::format("${} << EOD\n", name);
  for (size_t i = 0; i < aggregates.size(); ++i) {
    const auto& a = aggregates[i];
    out += fmt::format("{} {} {} \"{}\"\n", i, columns(a.iqm, 100), columns(a.mean, 100), a.method);
  }
  return out + "EOD\n";
}

// A panel of horizontal CI bars, rows from `block`: columns (index, ..., label), the point
// and its ends at `first`, `first`+1, `first`+2 (x low, x, x high).
std::string bars_panel(const std::string& title, int first) {
  return fmt::format(
      "set title {5}\n"
      "plot $final using {1}:($1-0.12):{0}:{2}:ytic(8) with xerrorbars pt 7 lw 2 lc rgb {3} "
      "title 'final step', $any using {1}:($1+0.12):{0}:{2} with xerrorbars pt 5 lw 2 lc rgb "
      "{4} title 'any step'\n",
      first, first + 1, first + 2, color(0), color(1), gnuplot_quote(title));
}

}  // namespace

void draw_aggregates(const std::vector<MethodAggregate>& final_step,
                     const std::vector<MethodAggregate>& any_step, const fs::path& png) {
  const int n = static_cast<int>(final_step.size());
  std::string script = terminal(png, 1100, 160 + 45 * n) + aggregate_block("final", final_step) +
                       aggregate_block("any", any_step);
  script += fmt::format(
      "set multiplot layout 1,2 title 'success % over all task x seed runs, 95 % stratified "
      "bootstrap CIs'\nset yrange [{}:-0.6]\nset xrange [-2:102]\nset xlabel 'success %'\n"
      "set key outside bottom center horizontal\n",
      n - 0.4);
  script += bars_panel("IQM (mean of the middle 50 %)", 2) + bars_panel("mean", 5);
  run_gnuplot(script + "unset multiplot\n");
}

void draw_improvements(const std::vector<Improvement>& improvements,
                       const std::vector<std::string>& methods, const fs::path& png) {
  auto rank = [&](const std::string& m) { return std::find(methods.begin(), methods.end(), m); };
  std::string block = "$pairs << EOD\n";
  int rows = 0;
  for (const auto& i : improvements) {
    if (rank(i.x) > rank(i.y)) continue;  // P(y > x) is 1 - P(x > y)
    block += fmt::format("{} {} \"P({} > {})\"\n", rows++, columns(i.p), i.x, i.y);
  }
  block += "EOD\n";
  std::string script = terminal(png, 1100, 140 + 45 * std::max(rows, 1)) + block;
  script += fmt::format(
      "set title 'probability of improvement, 95 % stratified bootstrap CIs'\n"
      "set xrange [0:1]\nset yrange [{}:-0.6]\nset xlabel 'P(X > Y)'\n"
      "set arrow from 0.5, graph 0 to 0.5, graph 1 nohead dt 2\n"
      "plot $pairs using 3:1:2:4:ytic(5) with xerrorbars pt 7 lw 2 lc rgb {} notitle\n",
      rows - 0.4, color(0));
  run_gnuplot(script);
}

void draw_profiles(const std::vector<Profile>& profiles, const fs::path& png) {
  std::string script = terminal(png, 1100, 500);
  std::vector<std::string> items;
  for (size_t i = 0; i < profiles.size(); ++i) {
    std::string name = fmt::format("p{}", i);
    script += band_block(name, profiles[i].thresholds, profiles[i].fraction, 1);
    items.push_back(band_and_line(name, i, profiles[i].method, "lines"));  // 51 thresholds
  }
  script +=
      "set title 'performance profiles: fraction of task x seed runs with final-step success "
      "above τ (95 % CI band)'\nset xrange [0:1]\nset yrange [-0.02:1.02]\n"
      "set xlabel 'success threshold τ'\nset ylabel 'fraction of runs > τ'\nset key top right\n";
  run_gnuplot(script + fmt::format("plot {}\n", fmt::join(items, ", ")));
}

void draw_learning_curves(const std::vector<std::string>& tasks,
                          const std::vector<std::string>& methods,
                          const std::vector<LearningCurve>& curves, const std::string& protocol,
                          const fs::path& png) {
  const int columns_n = tasks.size() > 1 ? 2 : 1;
  const int rows = static_cast<int>((tasks.size() + columns_n - 1) / columns_n);
  std::string script = terminal(png, 1100, 60 + 360 * rows), panels;
  for (size_t t = 0; t < tasks.size(); ++t) {
    std::vector<std::string> items;
    for (const auto& c : curves) {
      if (c.task != tasks[t]) continue;
      size_t m = std::find(methods.begin(), methods.end(), c.method) - methods.begin();
      std::string name = fmt::format("c{}_{}", t, m);
      script += band_block(name, c.step, c.success, 1e-3);
      items.push_back(band_and_line(name, m, fmt::format("{} ({})", c.method, seeds_text(c)),
                                    "linespoints pt 7 ps 0.5"));  // a point per evaluation
    }
    panels += fmt::format("set title {}\n", gnuplot_quote(tasks[t]));
    panels += items.empty() ? "set label 1 'no evaluations' at graph 0.4, graph 0.5\nplot NaN "
                              "notitle\nunset label 1\n"
                            : fmt::format("plot {}\n", fmt::join(items, ", "));
  }
  // x from 0: training starts there, and a single evaluation would give a degenerate range; the
  // key below the panels: success curves flicker over a panel's whole height, hiding a key inside
  script += fmt::format(
      "set multiplot layout {},{} title '{} eval success: mean over seeds, 95 % "
      "bootstrap CI band'\nset yrange [-0.02:1.02]\nset xrange [0:*]\nset xlabel 'env steps "
      "(thousands)'\n"
      "set ylabel 'success rate'\nset key below horizontal\n",
      rows, columns_n, protocol);
  run_gnuplot(script + panels + "unset multiplot\n");
}

}  // namespace lagea::experiments

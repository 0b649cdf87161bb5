// Learning curves through the real gnuplot: the panels a run logged, seeds banded, and a
// missing gnuplot is one clear error (a finished run only notes it).
#include "experiments/plot.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "core/files.h"
#include "experiments/run_config.h"
#include "render/image.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

// A run directory with `episodes` metrics rows of the given columns and an eval every 2.
RunDir make_run(const std::string& name, const std::vector<std::string>& columns, int seed) {
  RunDir dir{fs::temp_directory_path() / "plot_test" / name};
  fs::remove_all(dir.root);
  fs::create_directories(dir.root);
  RunConfig config;
  config.env.seed = seed;
  config.train.method = "lagea";
  write_file_atomic(dir.config(), to_toml(config));
  std::vector<std::string> header = {"step", "return", "success"};
  header.insert(header.end(), columns.begin(), columns.end());
  CsvLog metrics(dir.metrics(), header),
      eval(dir.eval(), {"step", "success", "success_any", "return"});
  for (int e = 1; e <= 20; ++e) {
    std::vector<double> row = {500.0 * e, -400.0 + 10 * e + seed, double(e % 3 == 0)};
    for (size_t c = 0; c < columns.size(); ++c) row.push_back(0.1 * (c + 1) * e + seed);
    metrics.row(row);
    if (e % 2 == 0) eval.row({500.0 * e, 0.05 * e, 0.1 * e, -300.0 + e});
  }
  return dir;
}

std::string svg_of(const RunDir& dir) { return read_file(dir.curves_svg()); }

TEST(Plot, PanelsForTheColumnsARunLoggedWithTitlesLabelsAndLegends) {
  RunDir run = make_run("lagea", {"critic_loss", "actor_loss", "r_goal", "rho", "loss_bce"}, 0);
  plot_runs({run.root}, run.curves_png(), run.curves_svg());
  render::Image png = render::read_png(run.curves_png().string());
  EXPECT_EQ(png.width, 1400);
  EXPECT_EQ(png.height, 60 + 400 * 3);  // six panels, two a row
  std::string svg = svg_of(run);
  for (const char* text : {"reach · lagea · seed 0", "Success", "eval, final step",
                           "eval, any step", "Shaped reward components", "r_goal (goal delta)",
                           "Alignment losses", "BCE", "SAC losses", "env steps", "ρ"}) {
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  }
}

TEST(Plot, APlainSacRunHasNoShapingPanelsAndSeedsAreBanded) {
  std::vector<fs::path> seeds;
  for (int s = 0; s < 3; ++s) seeds.push_back(make_run(fmt::format("sac{}", s), {}, s).root);
  RunDir out{seeds[0]};
  plot_runs(seeds, out.curves_png(), out.curves_svg());
  std::string svg = svg_of(out);
  EXPECT_NE(svg.find("3 runs"), std::string::npos);
  EXPECT_NE(svg.find("band min–max"), std::string::npos);
  EXPECT_EQ(svg.find("Alignment losses"), std::string::npos);
  EXPECT_EQ(render::read_png(out.curves_png().string()).height, 60 + 400);  // two panels
}

TEST(Plot, WithoutGnuplotAnErrorSaysWhatToInstallAndAFinishedRunGoesOn) {
  RunDir run = make_run("no_gnuplot", {}, 0);
  fs::remove(run.curves_png());
  setenv("PATH", "/nonexistent", 1);  // this test's own process (ctest runs each alone)
  try {
    plot_runs({run.root}, run.curves_png(), run.curves_svg());
    FAIL() << "no error without gnuplot";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install gnuplot-nox"), std::string::npos);
  }
  testing::internal::CaptureStderr();
  plot_finished_run(run);
  std::string note = testing::internal::GetCapturedStderr();
  EXPECT_NE(note.find("curves not drawn"), std::string::npos) << note;
  EXPECT_EQ(std::count(note.begin(), note.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(run.curves_png()));
}

}  // namespace
}  // namespace lagea::experiments

#include <fmt/format.h>

#include "cli/command.h"
#include "core/error.h"
#include "experiments/plot.h"
#include "experiments/run_dir.h"

namespace lagea::cli {

Command plot_command() {
  return {
      "plot", "draw learning curves of a run, or of several runs (seeds) banded (curves.png/.svg)",
      [](CLI::App& sub) {
        auto dirs = std::make_shared<std::vector<std::string>>();
        auto out = std::make_shared<std::string>();
        sub.add_option("run_dirs", *dirs, "run directories (several: mean and min-max band)")
            ->required();
        sub.add_option("--out", *out,
                       "PNG to write, an SVG beside it (default, for one run: "
                       "RUN_DIR/curves.png)");
        return [dirs, out]() -> nlohmann::json {
          if (out->empty() && dirs->size() > 1) {
            fail(
                "plotting {} runs needs --out FILE.png (one run's curves go into its "
                "directory)",
                dirs->size());
          }
          std::filesystem::path png = out->empty() ? experiments::RunDir{dirs->front()}.curves_png()
                                                   : std::filesystem::path(*out);
          std::filesystem::path svg = std::filesystem::path(png).replace_extension(".svg");
          experiments::plot_runs({dirs->begin(), dirs->end()}, png, svg);
          fmt::print("wrote {} and {}\n", png.string(), svg.string());
          return {{"png", png.string()}, {"svg", svg.string()}};
        };
      }};
}

}  // namespace lagea::cli

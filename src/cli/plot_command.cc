#include <fmt/format.h>

#include "cli/command.h"
#include "experiments/plot.h"
#include "experiments/run_dir.h"

namespace lagea::cli {

Command plot_command() {
  return {"plot", "draw a run's learning curve (RUN_DIR/curve.png)", [](CLI::App& sub) {
            auto dir = std::make_shared<std::string>();
            auto out = std::make_shared<std::string>();
            sub.add_option("run_dir", *dir, "run directory")->required();
            sub.add_option("--out", *out, "PNG to write (default RUN_DIR/curve.png)");
            return [dir, out]() -> nlohmann::json {
              std::filesystem::path png =
                  out->empty() ? experiments::RunDir{*dir}.curve() : std::filesystem::path(*out);
              experiments::plot_run(*dir, png);
              fmt::print("wrote {}\n", png.string());
              return {{"out", png.string()}};
            };
          }};
}

}  // namespace lagea::cli

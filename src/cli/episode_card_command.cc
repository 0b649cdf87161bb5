#include <fmt/format.h>

#include "cli/command.h"
#include "experiments/episode_card.h"

namespace lagea::cli {

Command episode_card_command() {
  return {"episode-card",
          "draw what the feedback saw in one training episode (RUN_DIR/cards/episode_<N>.png)",
          [](CLI::App& sub) {
            auto dir = std::make_shared<std::string>();
            auto episode = std::make_shared<int64_t>(-1);
            auto out = std::make_shared<std::string>();
            sub.add_option("run_dir", *dir, "run directory")->required();
            sub.add_option("--episode", *episode, "episode id (-1: the last one logged)")
                ->capture_default_str();
            sub.add_option("--out", *out, "PNG to write (default RUN_DIR/cards/episode_<N>.png)");
            return [dir, episode, out]() -> nlohmann::json {
              auto png = experiments::write_episode_card(*dir, *episode, *out);
              fmt::print("wrote {}\n", png.string());
              return {{"out", png.string()}};
            };
          }};
}

}  // namespace lagea::cli

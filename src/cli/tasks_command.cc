#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "tasks/registry.h"

namespace lagea::cli {

Command tasks_command() {
  return {"tasks",
          "list the registered tasks of every family (name, family, dimensions, horizon, "
          "cameras, instruction)",
          [](CLI::App&) {
            return []() -> nlohmann::json {
              nlohmann::json list = nlohmann::json::array();
              for (const tasks::Family* family : tasks::families()) {
                for (auto factory : family->tasks) {
                  const auto task = factory();
                  const auto& info = task->info();
                  std::cout << fmt::format("{:<26} {:<10} {}\n", info.name, family->name,
                                           info.instruction);
                  list.push_back({{"name", info.name},
                                  {"family", family->name},
                                  {"obs_dim", tasks::obs_dim(*family, info)},
                                  {"obs_layout", family->obs_layout},
                                  {"action_dim", family->action_dim},
                                  {"action_meaning", family->action_meaning},
                                  {"horizon", family->horizon},
                                  {"substeps", family->substeps},
                                  {"instruction", info.instruction},
                                  {"variants", {"fixed", "random"}},
                                  {"scene", info.scene},
                                  {"upstream_scene", info.upstream_scene},
                                  {"default_camera", family->default_camera},
                                  {"cameras", family->cameras}});
                }
              }
              return {{"tasks", list}};
            };
          }};
}

}  // namespace lagea::cli

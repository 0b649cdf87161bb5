#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "env/environment.h"
#include "tasks/registry.h"

namespace lagea::cli {
namespace {

constexpr const char* kCameras[] = {"topview", "corner", "corner2", "corner3", "behindGripper",
                                    "gripperPOV"};

}  // namespace

Command tasks_command() {
  return {"tasks", "list the registered tasks (name, suite, dimensions, instruction, cameras)",
          [](CLI::App&) {
            return []() -> nlohmann::json {
              nlohmann::json list = nlohmann::json::array();
              for (auto factory : tasks::registry()) {
                const auto task = factory();
                const auto& info = task->info();
                std::cout << fmt::format("{:<26} {}\n", info.name, info.instruction);
                list.push_back({{"name", info.name},
                                {"suite", "metaworld-mt10"},
                                {"obs_dim", env::Environment::kObsDim},
                                {"action_dim", env::Environment::kActionDim},
                                {"horizon", env::Environment::kHorizon},
                                {"instruction", info.instruction},
                                {"variants", {"fixed", "random"}},
                                {"scene", info.scene},
                                {"upstream_scene", info.upstream_scene},
                                {"cameras", kCameras}});
              }
              return {{"tasks", list}};
            };
          }};
}

}  // namespace lagea::cli

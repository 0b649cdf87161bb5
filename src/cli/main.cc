// lagea: the command-line entry point. It only parses flags and calls library code.
// Exit status: 0 done; 2 an error (one line on stderr); 3 interrupted by SIGINT/SIGTERM after
// writing the checkpoint (`--resume` continues); CLI11's own codes for bad flags.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/command.h"
#include "core/allocator.h"
#include "core/error.h"

namespace {

constexpr int kExitError = 2;
constexpr int kExitInterrupted = 3;

}  // namespace

int main(int argc, char** argv) {
  using namespace lagea::cli;
  lagea::keep_freed_heap_memory();
  CLI::App app{"lagea: language-guided reward shaping for robot manipulation RL (LaGEA)"};
  app.require_subcommand(1);
  bool json = false;
  std::function<nlohmann::json()> action;
  for (const auto& command : commands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    sub->add_flag("--json", json, "print one JSON object as the last line of output");
    auto run = command.setup(*sub);
    sub->callback([&action, run] { action = run; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    nlohmann::json summary = action();
    if (json) std::cout << summary.dump() << std::endl;
    if (summary.is_object() && summary.value("interrupted", false)) return kExitInterrupted;
  } catch (const lagea::Error& e) {
    std::cerr << "lagea: error: " << e.what() << std::endl;
    return kExitError;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "lagea: error: " << e.what() << std::endl;
    return kExitError;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "lagea: error: malformed JSON: " << e.what() << std::endl;
    return kExitError;
  } catch (const std::exception& e) {  // nothing else should get here: say so
    std::cerr << "lagea: internal error (please report it): " << e.what() << std::endl;
    return kExitError;
  } catch (...) {
    std::cerr << "lagea: internal error (please report it): unknown exception" << std::endl;
    return kExitError;
  }
  return 0;
}

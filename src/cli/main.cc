// lagea: the command-line entry point. It only parses flags and calls library code.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/command.h"
#include "core/allocator.h"
#include "core/error.h"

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
  } catch (const lagea::Error& e) {
    std::cerr << "lagea: error: " << e.what() << std::endl;
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "lagea: error: " << e.what() << std::endl;
    return 2;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "lagea: error: malformed JSON: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {  // nothing else should get here: say so
    std::cerr << "lagea: internal error (please report it): " << e.what() << std::endl;
    return 2;
  } catch (...) {
    std::cerr << "lagea: internal error (please report it): unknown exception" << std::endl;
    return 2;
  }
  return 0;
}

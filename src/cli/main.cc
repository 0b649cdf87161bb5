// lagea: the command-line entry point. It only parses flags and calls library code.
// Exit status: 0 done; 2 an error (one line on stderr); 3 interrupted by SIGINT/SIGTERM/SIGUSR1
// after writing the checkpoint (`--resume` continues); CLI11's own codes for bad flags.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/command.h"
#include "core/allocator.h"
#include "core/error.h"
#include "core/nearest.h"
#include "render/gl_context.h"

namespace {

constexpr int kExitError = 2;
constexpr int kExitInterrupted = 3;

// One line on stderr; with --json also {"ok": false, "error": ...} as the last line of stdout,
// so a script reading the JSON gets an answer on failure too.
int failed(const char* kind, const std::string& message, bool json) {
  std::cerr << "lagea: " << kind << ": " << message << std::endl;
  if (json) {
    nlohmann::json out = {{"ok", false}, {"error", message}};
    std::cout << out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
  }
  return kExitError;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lagea::cli;
  lagea::keep_freed_heap_memory();
  lagea::render::rasterize_on_calling_thread();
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
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::vector<std::string> names;
    for (const auto& command : commands()) names.emplace_back(command.name);
    bool unknown_command = argc > 1 && argv[1][0] != '-' &&
                           std::find(names.begin(), names.end(), argv[1]) == names.end();
    std::string what = unknown_command ? fmt::format("unknown subcommand '{}'{}", argv[1],
                                                     lagea::did_you_mean(argv[1], names))
                                       : e.what();
    return failed("error", fmt::format("{}; see --help", what), false);
  }
  try {
    nlohmann::json summary = action();
    if (json) std::cout << summary.dump() << std::endl;
    if (summary.is_object() && summary.value("interrupted", false)) return kExitInterrupted;
  } catch (const lagea::Error& e) {
    return failed("error", e.what(), json);
  } catch (const std::filesystem::filesystem_error& e) {
    return failed("error", e.what(), json);
  } catch (const nlohmann::json::exception& e) {
    return failed("error", fmt::format("malformed JSON: {}", e.what()), json);
  } catch (const std::exception& e) {  // nothing else should get here: say so
    return failed("internal error (please report it)", e.what(), json);
  } catch (...) {
    return failed("internal error (please report it)", "unknown exception", json);
  }
  return 0;
}

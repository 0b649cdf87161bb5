// Subcommands: each registers itself on the CLI11 app and reports a JSON summary.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lagea::cli {

// A subcommand: name, one-line description, and a function that adds its options to `sub`
// and returns the action to run once parsing succeeded. The action returns the JSON summary.
struct Command {
  const char* name;
  const char* description;
  std::function<std::function<nlohmann::json()>(CLI::App& sub)> setup;
};

// The table of all subcommands (commands.cc): adding one touches one place.
const std::vector<Command>& commands();

// This process's command line as "lagea probe-reward --task all ...", for a report to say what
// made it.
std::string command_line();

// Each subcommand's registration, one per file.
Command render_command();
Command tasks_command();
Command rollout_command();
Command goal_image_command();
Command probe_encoder_command();
Command fit_encoder_command();
Command probe_reward_command();
Command probe_run_command();
Command train_command();
Command eval_command();
Command plot_command();
Command episode_card_command();
Command reflect_command();
Command sweep_command();
Command report_command();
Command experiment_command();
Command trajectory_strip_command();

}  // namespace lagea::cli

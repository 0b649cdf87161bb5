#include "cli/command.h"
#include "core/files.h"

namespace lagea::cli {

const std::vector<Command>& commands() {
  // one command per line
  // clang-format off
  static const std::vector<Command> table = {
      render_command(),
      tasks_command(),
      rollout_command(),
      goal_image_command(),
      probe_encoder_command(),
      fit_encoder_command(),
      probe_reward_command(),
      probe_run_command(),
      train_command(),
      eval_command(),
      plot_command(),
      episode_card_command(),
      reflect_command(),
      sweep_command(),
      report_command(),
      experiment_command(),
      trajectory_strip_command(),
  };
  // clang-format on
  return table;
}

std::string command_line() {
  std::string text = read_file("/proc/self/cmdline"), out = "lagea";
  size_t end = text.find('\0');  // skip the program's own path
  while (end != std::string::npos && end + 1 < text.size()) {
    size_t next = text.find('\0', end + 1);
    out += " " + text.substr(end + 1, next - end - 1);
    end = next;
  }
  return out;
}

}  // namespace lagea::cli

#include "cli/command.h"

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

}  // namespace lagea::cli

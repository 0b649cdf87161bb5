#include "cli/command.h"

namespace lagea::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      render_command(),
  };
  return table;
}

}  // namespace lagea::cli

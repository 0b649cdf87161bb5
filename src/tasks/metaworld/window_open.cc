// window-open-v2: slide the pane open until handleOpenStart is within 0.05 (in x) of the goal,
// window + (0.2, 0, 0), from a closed start.
#include "tasks/metaworld/window_task.h"

namespace lagea::tasks {

std::unique_ptr<Task> make_window_open() {
  return std::make_unique<mw::WindowTask>(TaskInfo{.name = "window-open-v2",
                                                   .family = mw::kFamily,
                                                   .instruction = "Push and open a window.",
                                                   .scene = "metaworld/window_horizontal.xml",
                                                   .upstream_scene = "sawyer_window_horizontal.xml",
                                                   .hand_init_pos = {0, 0.4, 0.2}},
                                          mw::WindowSpec{.low = {-0.1, 0.7, 0.16},
                                                         .high = {0.1, 0.9, 0.16},
                                                         .goal_offset = {0.2, 0.0, 0.0},
                                                         .start = 0.0,
                                                         .site = "handleOpenStart",
                                                         .direction = 1.0});
}

}  // namespace lagea::tasks

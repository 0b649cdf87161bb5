// window-close-v2: the pane starts open (slide 0.2); slide it closed until handleCloseStart is
// within 0.05 (in x) of the goal, the window's own position.
#include "tasks/metaworld/window_task.h"

namespace lagea::tasks {

std::unique_ptr<Task> make_window_close() {
  return std::make_unique<mw::WindowTask>(TaskInfo{.name = "window-close-v2",
                                                   .family = mw::kFamily,
                                                   .instruction = "Push and close a window.",
                                                   .scene = "metaworld/window_horizontal.xml",
                                                   .upstream_scene = "sawyer_window_horizontal.xml",
                                                   .hand_init_pos = {0, 0.4, 0.2}},
                                          mw::WindowSpec{.low = {0.0, 0.75, 0.2},
                                                         .high = {0.0, 0.9, 0.2},
                                                         .goal_offset = {0.0, 0.0, 0.0},
                                                         .start = 0.2,
                                                         .site = "handleCloseStart",
                                                         .direction = -1.0});
}

}  // namespace lagea::tasks

// Meta-World (v2, MT10) as a task family: upstream's spaces, horizon, frame skip, cameras and
// naming scheme, the Sawyer embodiment and the ten tasks.
#include "tasks/family.h"

#include <algorithm>

#include "core/error.h"
#include "tasks/metaworld/common.h"
#include "tasks/metaworld/sawyer.h"

namespace lagea::tasks {

// Each task file defines its factory; listing it here registers it (MT10 order).
std::unique_ptr<Task> make_reach();
std::unique_ptr<Task> make_push();
std::unique_ptr<Task> make_pick_place();
std::unique_ptr<Task> make_door_open();
std::unique_ptr<Task> make_drawer_open();
std::unique_ptr<Task> make_drawer_close();
std::unique_ptr<Task> make_button_press_topdown();
std::unique_ptr<Task> make_peg_insert_side();
std::unique_ptr<Task> make_window_open();
std::unique_ptr<Task> make_window_close();

namespace {

bool strip_suffix(std::string& text, std::string_view suffix) {
  if (!text.ends_with(suffix)) return false;
  text.resize(text.size() - suffix.size());
  return true;
}

// "reach", "reach-v2", "reach-v2-goal-hidden" (= fixed) or "reach-v2-goal-observable" (= random).
std::optional<TaskName> resolve(const Family& family, std::string_view name) {
  TaskName out{.family = &family};
  std::string base(name);
  if (strip_suffix(base, "-goal-hidden"))
    out.variant = "fixed";
  else if (strip_suffix(base, "-goal-observable"))
    out.variant = "random";
  const bool versioned = strip_suffix(base, "-v2");
  out.task = base + "-v2";
  const auto names = family.task_names();
  if (std::find(names.begin(), names.end(), out.task) == names.end()) return std::nullopt;
  if (!versioned && !out.variant.empty()) {
    fail("task '{}' is not known: a -goal-hidden/-goal-observable name needs -v2 before it", name);
  }
  return out;
}

}  // namespace

Family metaworld_family() {
  return {
      .name = mw::kFamily,
      .obs_dim = 39,
      .obs_layout =
          "hand 0:3, finger opening 3, object position 4:7 and quaternion 7:11, "
          "zeros 11:18, previous frame 18:36, goal 36:39 (zero when hidden)",
      .action_dim = 4,
      .action_meaning = "mocap += clip(a0:3) / 100 within the hand box; fingers ctrl = [a3, -a3]",
      .horizon = 500,
      .substeps = 5,
      .default_camera = "corner2",  // the LaGEA training camera
      .cameras = {"topview", "corner", "corner2", "corner3", "behindGripper", "gripperPOV"},
      // Dense rewards span 0..10 as upstream's shaped rewards do: SAC's temperature (alpha 1 at
      // the start) is tuned to that scale, and a 0..1 reward is drowned by the entropy bonus.
      .dense_reward_scale = 10.0,
      .upstream_dir = "sawyer_xyz",
      .tasks = {make_reach, make_push, make_pick_place, make_door_open, make_drawer_open,
                make_drawer_close, make_button_press_topdown, make_peg_insert_side,
                make_window_open, make_window_close},
      .make_embodiment = mw::make_sawyer,
      .resolve = resolve,
  };
}

}  // namespace lagea::tasks

#include "tasks/registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.h"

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

const std::vector<TaskFactory>& registry() {
  static const std::vector<TaskFactory> table = {
      make_reach,
      make_push,
      make_pick_place,
      make_door_open,
      make_drawer_open,
      make_drawer_close,
      make_button_press_topdown,
      make_peg_insert_side,
      make_window_open,
      make_window_close,
  };
  return table;
}

std::vector<std::string> task_names() {
  std::vector<std::string> names;
  for (auto factory : registry()) names.push_back(factory()->info().name);
  return names;
}

namespace {

bool strip_suffix(std::string& text, std::string_view suffix) {
  if (text.size() < suffix.size() || text.compare(text.size() - suffix.size(), suffix.size(),
                                                  suffix) != 0) {
    return false;
  }
  text.resize(text.size() - suffix.size());
  return true;
}

}  // namespace

TaskName resolve_task_name(std::string_view name) {
  TaskName out;
  std::string base(name);
  if (strip_suffix(base, "-goal-hidden")) out.variant = "fixed";
  else if (strip_suffix(base, "-goal-observable")) out.variant = "random";
  if (!strip_suffix(base, "-v2") && !out.variant.empty()) {
    fail("task '{}' is not known: a -goal-hidden/-goal-observable name needs -v2 before it", name);
  }
  out.task = base + "-v2";
  const auto names = task_names();
  for (const auto& known : names) {
    if (known == out.task) return out;
  }
  fail("task '{}' is not known (expected one of: {})", name, fmt::join(names, ", "));
}

std::unique_ptr<Task> make_task(std::string_view name) {
  const std::string task = resolve_task_name(name).task;
  for (auto factory : registry()) {
    auto made = factory();
    if (made->info().name == task) return made;
  }
  LAGEA_CHECK(false);  // resolve_task_name only returns registered names
  return nullptr;
}

}  // namespace lagea::tasks

// The explicit list of tasks (one line per task in registry.cc) and name resolution.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tasks/task.h"

namespace lagea::tasks {

using TaskFactory = std::unique_ptr<Task> (*)();

// Every registered task, in MT10 order.
const std::vector<TaskFactory>& registry();
// Upstream names of all registered tasks ("reach-v2", ...).
std::vector<std::string> task_names();

// Resolves "reach", "reach-v2", "reach-v2-goal-hidden" or "reach-v2-goal-observable".
struct TaskName {
  std::string task;     // upstream name, "reach-v2"
  std::string variant;  // "fixed" or "random" when the name carried a suffix, else ""
};
// Throws lagea::Error listing the known tasks when `name` is not one of them.
TaskName resolve_task_name(std::string_view name);
std::unique_ptr<Task> make_task(std::string_view name);

}  // namespace lagea::tasks

// The explicit list of task families (one line per built-in family in registry.cc, more at run
// time through register_family) and name resolution across them.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tasks/family.h"

namespace lagea::tasks {

// Every family: the built-in ones in registry order, then those registered at run time. The
// pointers stay valid for the life of the process.
std::vector<const Family*> families();
// Adds a family (tests, users' extensions). Throws lagea::Error for an incomplete spec, a task
// that does not name this family in its info, or a family or task name already taken.
const Family& register_family(Family family);
// Throws lagea::Error listing the known families.
const Family& family(std::string_view name);
// Null when no family is called `name`.
const Family* find_family(std::string_view name);

// Canonical names of all tasks of all families ("reach-v2", ...).
std::vector<std::string> task_names();
// Resolves a user's name through the families (Meta-World: "reach", "reach-v2",
// "reach-v2-goal-hidden", "reach-v2-goal-observable"). Throws lagea::Error listing the known
// tasks when no family knows `name`.
TaskName resolve_task_name(std::string_view name);
// The canonical task names `name` stands for: "all" every task, a family its tasks, else the one
// task (throws as resolve_task_name for an unknown name).
std::vector<std::string> tasks_named(std::string_view name);
// The same for each name in turn, concatenated.
std::vector<std::string> tasks_named(const std::vector<std::string>& names);
std::unique_ptr<Task> make_task(std::string_view name);

}  // namespace lagea::tasks

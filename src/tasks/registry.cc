#include "tasks/registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <mutex>

#include "core/error.h"
#include "core/nearest.h"

namespace lagea::tasks {

// Each family's folder defines its spec; listing it here makes it built in.
Family metaworld_family();
Family fetch_family();

namespace {

constexpr Family (*kBuiltin[])() = {
    metaworld_family,
    fetch_family,
};

void validate(const Family& f, const std::vector<std::unique_ptr<const Family>>& known) {
  if (f.name.empty()) fail("a task family needs a name");
  if (f.obs_dim < 1 || f.action_dim < 1 || f.horizon < 1 || f.substeps < 1) {
    fail("family '{}': obs_dim {}, action_dim {}, horizon {} and substeps {} must be >= 1", f.name,
         f.obs_dim, f.action_dim, f.horizon, f.substeps);
  }
  if (f.tasks.empty() || !f.make_embodiment) {
    fail("family '{}' needs tasks and an embodiment factory", f.name);
  }
  const auto listed = [&](const std::string& camera) {
    return std::find(f.cameras.begin(), f.cameras.end(), camera) != f.cameras.end();
  };
  if (!listed(f.default_camera)) {
    fail("family '{}': default camera '{}' is not in its camera list", f.name, f.default_camera);
  }
  for (const View& v : f.views) {
    if (!listed(v.name)) fail("family '{}': view '{}' is not in its camera list", f.name, v.name);
  }
  for (auto factory : f.tasks) {
    const auto task = factory();
    if (task->info().family != f.name) {
      fail("task '{}' says it belongs to family '{}', not '{}'", task->info().name,
           task->info().family, f.name);
    }
  }
  for (const auto& other : known) {
    if (other->name == f.name) fail("task family '{}' is already registered", f.name);
    for (const auto& name : f.task_names()) {
      const auto taken = other->task_names();
      if (std::find(taken.begin(), taken.end(), name) != taken.end()) {
        fail("task '{}' of family '{}' is already a task of family '{}'", name, f.name,
             other->name);
      }
    }
  }
}

// The families, built-in first. Registration may happen on any thread.
class Store {
 public:
  Store() {
    for (auto make : kBuiltin) add(make());
  }
  const Family& add(Family family) {
    std::lock_guard lock(mutex_);
    validate(family, list_);
    list_.push_back(std::make_unique<const Family>(std::move(family)));
    return *list_.back();
  }
  std::vector<const Family*> all() {
    std::lock_guard lock(mutex_);
    std::vector<const Family*> out;
    for (const auto& f : list_) out.push_back(f.get());
    return out;
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<const Family>> list_;
};

Store& store() {
  static Store s;
  return s;
}

std::optional<TaskName> exact_name(const Family& family, std::string_view name) {
  for (const auto& known : family.task_names()) {
    if (known == name) return TaskName{known, "", &family};
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::string> Family::task_names() const {
  std::vector<std::string> names;
  for (auto factory : tasks) names.push_back(factory()->info().name);
  return names;
}

const View* Family::view(std::string_view camera) const {
  for (const View& v : views) {
    if (v.name == camera) return &v;
  }
  return nullptr;
}

int obs_dim(const Family& family, const TaskInfo& task) {
  return task.obs_dim > 0 ? task.obs_dim : family.obs_dim;
}

std::vector<const Family*> families() { return store().all(); }

const Family& register_family(Family family) { return store().add(std::move(family)); }

const Family* find_family(std::string_view name) {
  for (const Family* f : families()) {
    if (f->name == name) return f;
  }
  return nullptr;
}

std::vector<std::string> tasks_named(std::string_view name) {
  if (name == "all") return task_names();
  if (const Family* f = find_family(name)) return f->task_names();
  return {resolve_task_name(name).task};
}

std::vector<std::string> tasks_named(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& name : names) {
    for (auto& task : tasks_named(name)) out.push_back(std::move(task));
  }
  return out;
}

const Family& family(std::string_view name) {
  if (const Family* f = find_family(name)) return *f;
  std::vector<std::string> names;
  for (const Family* f : families()) names.push_back(f->name);
  fail("task family '{}' is not known (expected one of: {})", name, fmt::join(names, ", "));
}

std::vector<std::string> task_names() {
  std::vector<std::string> names;
  for (const Family* f : families()) {
    for (auto& name : f->task_names()) names.push_back(std::move(name));
  }
  return names;
}

TaskName resolve_task_name(std::string_view name) {
  for (const Family* f : families()) {
    auto resolved = f->resolve ? f->resolve(*f, name) : exact_name(*f, name);
    if (resolved) return *resolved;
  }
  std::vector<std::string> known = task_names();
  for (const auto& n : task_names()) {  // without a version suffix ("-v2"), as users type them
    size_t v = n.rfind("-v");
    bool versioned =
        v != std::string::npos && v + 2 < n.size() &&
        std::all_of(n.begin() + v + 2, n.end(), [](char c) { return std::isdigit(c); });
    if (versioned) known.push_back(n.substr(0, v));
  }
  fail("task '{}' is not known{} (expected one of: {})", name, did_you_mean(name, known),
       fmt::join(task_names(), ", "));
}

std::unique_ptr<Task> make_task(std::string_view name) {
  const TaskName resolved = resolve_task_name(name);
  for (auto factory : resolved.family->tasks) {
    auto made = factory();
    if (made->info().name == resolved.task) return made;
  }
  LAGEA_CHECK(false);  // resolvers only return their family's tasks
  return nullptr;
}

}  // namespace lagea::tasks

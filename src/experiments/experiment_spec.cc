#include "experiments/experiment_spec.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <set>

#include "core/error.h"
#include "core/nearest.h"
#include "experiments/run_dir.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSpecKeys = {
    "reproduces", "description", "tasks", "seeds", "variant", "steps", "sets", "methods", "arm"};
const std::vector<std::string> kArmKeys = {"name", "method", "methods", "sets"};

// The spec being read, for messages that name the file and key.
struct Reader {
  const std::string& spec;

  void only_keys(const toml::table& t, const std::vector<std::string>& keys,
                 const char* where) const {
    for (const auto& [key, value] : t) {
      std::string k(key.str());
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
        fail("experiment {}: unknown key '{}'{} in {} (expected one of {})", spec, k,
             did_you_mean(k, keys), where, fmt::join(keys, ", "));
      }
    }
  }
  std::string text(const toml::table& t, const char* key, std::string fallback = "") const {
    if (!t.contains(key)) return fallback;
    auto v = t[key].value<std::string>();
    if (!v) fail("experiment {}: '{}' must be a string", spec, key);
    return *v;
  }
  template <typename T>
  std::vector<T> list(const toml::table& t, const char* key) const {
    std::vector<T> out;
    if (!t.contains(key)) return out;
    const toml::array* a = t[key].as_array();
    if (!a) fail("experiment {}: '{}' must be an array", spec, key);
    for (const auto& item : *a) {
      auto v = item.value<T>();
      if (!v) fail("experiment {}: '{}' holds a value of the wrong type", spec, key);
      out.push_back(*v);
    }
    return out;
  }
  ExperimentArm arm(const toml::table& t) const {
    only_keys(t, kArmKeys, "an [[arm]]");
    ExperimentArm a{text(t, "name"), list<std::string>(t, "methods"), list<std::string>(t, "sets")};
    if (t.contains("method")) a.methods.push_back(text(t, "method"));
    if (a.methods.empty()) fail("experiment {}: arm '{}' has no method", spec, a.name);
    return a;
  }
};

void check_arms(const ExperimentSpec& s) {
  if (s.arms.empty()) fail("experiment {}: no `methods` and no [[arm]]", s.name);
  std::set<std::string> names;
  for (const auto& a : s.arms) {
    if (s.arms.size() > 1 && a.name.empty()) {
      fail("experiment {}: with several arms each needs a name (its directory)", s.name);
    }
    if (a.name.find('/') != std::string::npos || a.name.starts_with('.')) {
      fail("experiment {}: arm name '{}' is not a directory name", s.name, a.name);
    }
    if (!names.insert(a.name).second) fail("experiment {}: two arms named '{}'", s.name, a.name);
  }
}

}  // namespace

ExperimentSpec parse_experiment(const std::string& content, const std::string& name) {
  toml::table t;
  try {
    t = toml::parse(content, name);
  } catch (const toml::parse_error& e) {
    fail("experiment {}: {} (line {})", name, e.description(), e.source().begin.line);
  }
  Reader r{name};
  r.only_keys(t, kSpecKeys, "the spec");
  ExperimentSpec s;
  s.name = name;
  s.reproduces = r.text(t, "reproduces");
  s.description = r.text(t, "description");
  s.tasks = r.list<std::string>(t, "tasks");
  s.seeds = r.list<int64_t>(t, "seeds");
  s.variant = r.text(t, "variant", s.variant);
  s.steps = t["steps"].value_or(int64_t{0});
  s.sets = r.list<std::string>(t, "sets");
  if (t.contains("methods")) s.arms.push_back({"", r.list<std::string>(t, "methods"), {}});
  if (const toml::array* arms = t["arm"].as_array()) {
    if (!s.arms.empty()) fail("experiment {}: both `methods` and [[arm]]: use one", name);
    for (const auto& a : *arms) {
      if (!a.is_table()) fail("experiment {}: 'arm' must be an array of tables", name);
      s.arms.push_back(r.arm(*a.as_table()));
    }
  }
  if (s.tasks.empty() || s.seeds.empty()) fail("experiment {}: needs tasks and seeds", name);
  if (s.steps < 1) fail("experiment {}: steps must be at least 1", name);
  check_arms(s);
  return s;
}

std::vector<ExperimentSpec> list_experiments(const fs::path& dir) {
  if (!fs::is_directory(dir)) fail("no experiment specs: '{}' is not a directory", dir.string());
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".toml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<ExperimentSpec> specs;
  for (const auto& f : files) specs.push_back(parse_experiment(read_file(f), f.stem().string()));
  return specs;
}

ExperimentSpec find_experiment(const fs::path& dir, const std::string& name) {
  std::vector<std::string> names;
  for (auto& s : list_experiments(dir)) {
    if (s.name == name) return s;
    names.push_back(s.name);
  }
  fail("unknown experiment '{}'{} (lagea experiment list; specs in {})", name,
       did_you_mean(name, names), dir.string());
}

std::vector<SweepPlan> experiment_plans(const ExperimentSpec& spec, const fs::path& out,
                                        const ExperimentOverrides& o) {
  std::vector<SweepPlan> plans;
  for (const auto& arm : spec.arms) {
    SweepPlan p;
    p.methods = arm.methods;
    p.tasks = spec.tasks;
    p.seeds = o.seeds.empty() ? spec.seeds : o.seeds;
    p.variant = spec.variant;
    p.steps = o.steps.value_or(spec.steps);
    p.out = arm.name.empty() ? out : out / arm.name;
    p.sets = spec.sets;
    p.sets.insert(p.sets.end(), arm.sets.begin(), arm.sets.end());
    plans.push_back(p);
  }
  return plans;
}

fs::path experiment_file(const fs::path& out) { return out / "experiment.toml"; }

std::string arm_label(const ExperimentArm& arm, const std::string& method) {
  if (arm.name.empty()) return method;
  return arm.methods.size() == 1 ? arm.name : arm.name + ":" + method;
}

}  // namespace lagea::experiments

#include "experiments/experiment_spec.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <map>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "core/nearest.h"
#include "experiments/run_dir.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSpecKeys = {"reproduces", "description", "tasks",    "seeds",
                                            "variant",    "steps",       "sets",     "methods",
                                            "arm",        "params",      "zero_shot"};
const std::vector<std::string> kArmKeys = {"name", "method", "methods", "sets", "tasks", "variant"};
const std::vector<std::string> kParamKeys = {"about", "default"};
const std::vector<std::string> kZeroShotKeys = {"arm", "cameras"};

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
    ExperimentArm a{text(t, "name"), list<std::string>(t, "methods"), list<std::string>(t, "sets"),
                    list<std::string>(t, "tasks"), text(t, "variant")};
    if (t.contains("method")) a.methods.push_back(text(t, "method"));
    if (a.methods.empty()) fail("experiment {}: arm '{}' has no method", spec, a.name);
    return a;
  }
  std::vector<ExperimentParam> params(const toml::table& t) const {
    std::vector<ExperimentParam> out;
    for (const auto& [key, value] : t) {
      const toml::table* p = value.as_table();
      if (!p) fail("experiment {}: params.{} must be a table (about, default)", spec, key.str());
      only_keys(*p, kParamKeys, "a [params.NAME]");
      ExperimentParam param{std::string(key.str()), text(*p, "about"), std::nullopt};
      if (p->contains("default")) param.fallback = text(*p, "default");
      if (param.about.empty()) fail("experiment {}: params.{} needs an `about`", spec, param.name);
      out.push_back(param);
    }
    return out;
  }
  ZeroShotCameras zero_shot(const toml::table& t) const {
    only_keys(t, kZeroShotKeys, "[zero_shot]");
    ZeroShotCameras z{text(t, "arm"), list<std::string>(t, "cameras")};
    if (z.arm.empty() || z.cameras.empty()) {
      fail("experiment {}: [zero_shot] needs an `arm` and `cameras`", spec);
    }
    return z;
  }
};

// Every `{NAME}` in a --set override is a declared parameter, every arm's or none.
void check_references(const ExperimentSpec& s) {
  std::vector<std::string> sets = s.sets;
  for (const auto& a : s.arms) sets.insert(sets.end(), a.sets.begin(), a.sets.end());
  std::map<std::string, std::string> placeholders;
  for (const auto& p : s.params) placeholders[p.name] = "x";
  expand_params(s.name, s.params, placeholders, sets);
}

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
  if (s.zero_shot.arm.empty()) return;
  auto trained = std::find_if(s.arms.begin(), s.arms.end(),
                              [&](const ExperimentArm& a) { return a.name == s.zero_shot.arm; });
  if (trained == s.arms.end() || trained->methods.size() != 1) {
    fail("experiment {}: [zero_shot] arm '{}' must be an arm of one method", s.name,
         s.zero_shot.arm);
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
  if (const toml::table* p = t["params"].as_table()) s.params = r.params(*p);
  if (const toml::table* z = t["zero_shot"].as_table()) s.zero_shot = r.zero_shot(*z);
  bool every_arm_has_tasks = std::all_of(s.arms.begin(), s.arms.end(),
                                         [](const ExperimentArm& a) { return !a.tasks.empty(); });
  if ((s.tasks.empty() && !every_arm_has_tasks) || s.seeds.empty()) {
    fail("experiment {}: needs tasks (the spec's or every arm's) and seeds", name);
  }
  if (s.steps < 1) fail("experiment {}: steps must be at least 1", name);
  check_arms(s);
  check_references(s);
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
    p.tasks = !o.tasks.empty() ? o.tasks : !arm.tasks.empty() ? arm.tasks : spec.tasks;
    p.seeds = o.seeds.empty() ? spec.seeds : o.seeds;
    p.variant = arm.variant.empty() ? spec.variant : arm.variant;
    p.steps = o.steps.value_or(spec.steps);
    p.out = arm.name.empty() ? out : out / arm.name;
    std::vector<std::string> sets = spec.sets;
    sets.insert(sets.end(), arm.sets.begin(), arm.sets.end());
    p.sets = expand_params(spec.name, spec.params, o.params, sets);
    p.sets.insert(p.sets.end(), o.sets.begin(), o.sets.end());
    plans.push_back(p);
  }
  return plans;
}

std::vector<const ExperimentParam*> required_params(const ExperimentSpec& spec) {
  std::vector<const ExperimentParam*> out;
  for (const auto& p : spec.params) {
    if (!p.fallback) out.push_back(&p);
  }
  return out;
}

fs::path experiment_file(const fs::path& out) { return out / "experiment.toml"; }

std::string arm_label(const ExperimentArm& arm, const std::string& method) {
  if (arm.name.empty()) return method;
  return arm.methods.size() == 1 ? arm.name : arm.name + ":" + method;
}

}  // namespace lagea::experiments

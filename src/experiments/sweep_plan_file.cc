#include "experiments/sweep_plan_file.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "experiments/run_dir.h"

namespace lagea::experiments {

namespace fs = std::filesystem;

namespace {

// Fails naming `what` when the saved and the wanted value differ.
template <typename T>
void check_field(const fs::path& out, const char* what, const std::vector<T>& saved,
                 const std::vector<T>& wanted) {
  if (saved == wanted) return;
  auto text = [](const std::vector<T>& v) {
    return v.empty() ? std::string("(none)") : fmt::format("{}", fmt::join(v, ","));
  };
  fail(
      "sweep directory '{}' was made by another plan: its {} {}, not {} (use another --out, or "
      "the flags it was made with)",
      out.string(), what, text(saved), text(wanted));
}

}  // namespace

fs::path plan_file(const fs::path& out) { return out / "sweep.json"; }

std::string plan_json(const SweepPlan& p) {
  nlohmann::json j = {{"methods", p.methods}, {"tasks", p.tasks}, {"seeds", p.seeds},
                      {"variant", p.variant}, {"steps", p.steps}, {"sets", p.sets}};
  return j.dump(2) + "\n";
}

std::optional<SweepPlan> load_plan(const fs::path& out) {
  if (!fs::exists(plan_file(out))) return std::nullopt;
  SweepPlan p;
  try {
    auto j = nlohmann::json::parse(read_file(plan_file(out)));
    j.at("methods").get_to(p.methods);
    j.at("tasks").get_to(p.tasks);
    j.at("seeds").get_to(p.seeds);
    j.at("variant").get_to(p.variant);
    j.at("steps").get_to(p.steps);
    j.at("sets").get_to(p.sets);
  } catch (const nlohmann::json::exception& e) {
    fail("sweep plan '{}' is malformed: {}", plan_file(out).string(), e.what());
  }
  p.out = out;
  return p;
}

void check_saved_plan(const SweepPlan& plan) {
  auto saved = load_plan(plan.out);
  if (!saved) return;
  check_field(plan.out, "methods are", saved->methods, plan.methods);
  check_field(plan.out, "tasks are", saved->tasks, plan.tasks);
  check_field(plan.out, "seeds are", saved->seeds, plan.seeds);
  check_field(plan.out, "variant is", std::vector{saved->variant}, std::vector{plan.variant});
  check_field(plan.out, "--steps are", std::vector{saved->steps}, std::vector{plan.steps});
  check_field(plan.out, "--set overrides are", saved->sets, plan.sets);
}

void save_or_check_plan(const SweepPlan& plan) {
  check_saved_plan(plan);
  if (fs::exists(plan_file(plan.out))) return;
  fs::create_directories(plan.out);
  write_file_atomic(plan_file(plan.out), plan_json(plan));
}

}  // namespace lagea::experiments

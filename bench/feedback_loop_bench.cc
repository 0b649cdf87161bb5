// The whole LaGEA training loop's throughput with three reflection sources, in one run (issue
// #22): the built-in critic; a loopback OpenAI-compatible server that answers valid reflections
// after `delay_s`; and one that, after the same delay, contradicts every observed outcome (as a
// small VLM often does) but is otherwise right. All in the default mode (delivery.wait = true,
// feedback.on_contradiction = repair); `--retry` adds the contradicting server under
// on_contradiction = retry, the old behaviour. Throughput = mean env-steps/s over the episodes
// with updates (metrics.csv's sps), as scripts/throughput.sh measures it.
//   feedback_loop_bench [--task reach] [--steps 4000] [--warmup 1000] [--delay 2] [--retry]
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/allocator.h"
#include "experiments/run_dir.h"
#include "experiments/trainer.h"
#include "net/test_server.h"
#include "render/gl_context.h"

namespace {

using namespace lagea;
using nlohmann::json;

// A reflection for the episode the request describes, read off the request's pinned schema;
// with `contradict`, its outcome is the opposite of the observed one and nothing else is wrong.
net::TestReply answer(const net::TestRequest& request, bool contradict, double delay_s) {
  json schema = json::parse(request.body)["response_format"]["json_schema"]["schema"];
  const json& p = schema["properties"];
  std::string observed = p["outcome"]["enum"][0];
  std::string code = p["primary_error"]["properties"]["code"]["enum"][0];
  std::string said = contradict ? (observed == "success" ? "failure" : "success") : observed;
  json reflection = {{"task", p["task"]["enum"][0]},
                     {"outcome", said},
                     {"primary_error", {{"code", code}, {"explanation", "One sentence."}}},
                     {"secondary_factors", json::array()},
                     {"key_frame_indices", {10}},
                     {"suggested_fix", "Move to the goal."},
                     {"confidence", 0.5},
                     {"summary", "The arm moved but did not finish the task."}};
  return {.body = net::chat_reply(reflection.dump()), .delay_s = delay_s};
}

struct Arm {
  std::string name;
  std::string vlm;  // "builtin" or the server's URL
  std::vector<std::string> sets;
};

struct Measured {
  double steps_per_s = 0;
  double delivered = 0, failed = 0, repaired = 0, late = 0;
};

Measured run(const Arm& arm, const std::string& task, int64_t steps, int64_t warmup) {
  namespace fs = std::filesystem;
  experiments::TrainOptions o;
  std::vector<std::string> sets = {"train.method=lagea",
                                   "env.task=" + task,
                                   "env.variant=fixed",
                                   fmt::format("train.steps={}", steps),
                                   fmt::format("train.warmup={}", warmup),
                                   "eval.every=100000000",
                                   "train.checkpoint_every=100000000",
                                   "feedback.vlm=" + arm.vlm};
  sets.insert(sets.end(), arm.sets.begin(), arm.sets.end());
  experiments::configure(o.config, "", sets);
  o.run_dir = fs::temp_directory_path() / fmt::format("lagea_feedback_loop_bench_{}", arm.name);
  fs::remove_all(o.run_dir);
  o.out = nullptr;
  experiments::RunDir dir{o.run_dir};
  experiments::train(std::move(o));
  experiments::CsvTable t = experiments::read_csv(dir.metrics());
  Measured m;
  int n = 0;
  for (const auto& row : t.rows) {
    if (std::isnan(row[t.column("critic_loss")])) continue;  // warm-up
    m.steps_per_s += row[t.column("sps")];
    ++n;
  }
  m.steps_per_s /= std::max(n, 1);
  const auto& last = t.rows.back();
  m.delivered = last[t.column("fb_delivered")], m.failed = last[t.column("fb_failed")];
  m.repaired = last[t.column("fb_repaired")], m.late = last[t.column("fb_late")];
  fs::remove_all(dir.root);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  lagea::render::rasterize_on_calling_thread();  // as the lagea CLI renders
  lagea::keep_freed_heap_memory();
  CLI::App app{"feedback_loop_bench: LaGEA loop throughput with three reflection sources"};
  std::string task = "reach";
  int64_t steps = 4000, warmup = 1000;
  double delay_s = 2.0;
  bool retry = false;
  app.add_option("--task", task)->capture_default_str();
  app.add_option("--steps", steps)->capture_default_str();
  app.add_option("--warmup", warmup)->capture_default_str();
  app.add_option("--delay", delay_s, "server seconds per reply")->capture_default_str();
  app.add_flag("--retry", retry, "also: the contradicting server with on_contradiction=retry");
  CLI11_PARSE(app, argc, argv);

  net::TestServer valid([&](const net::TestRequest& r, int) { return answer(r, false, delay_s); });
  net::TestServer wrong([&](const net::TestRequest& r, int) { return answer(r, true, delay_s); });
  std::string timeout = fmt::format("feedback.http.read_timeout_s={}", delay_s + 10);
  std::vector<Arm> arms = {
      {"builtin", "builtin", {}},
      {"valid_server", "openai:" + valid.url() + "/v1", {timeout}},
      {"contradicting_server", "openai:" + wrong.url() + "/v1", {timeout}},
  };
  if (retry) {
    arms.push_back({"contradicting_retry",
                    "openai:" + wrong.url() + "/v1",
                    {timeout, "feedback.on_contradiction=retry"}});
  }
  fmt::print("lagea on {} (fixed), {} steps, warm-up {}, server delay {:.1f} s\n", task, steps,
             warmup, delay_s);
  double base = 0;
  for (const auto& arm : arms) {
    Measured m = run(arm, task, steps, warmup);
    if (base == 0) base = m.steps_per_s;
    fmt::print(
        "{:22s} {:6.1f} env-steps/s  ({:.2f} of builtin)  delivered {:.0f}, failed {:.0f}, "
        "repaired {:.0f}, late {:.0f}\n",
        arm.name, m.steps_per_s, m.steps_per_s / base, m.delivered, m.failed, m.repaired, m.late);
    std::fflush(stdout);
  }
  fmt::print("rerun: build/bench/feedback_loop_bench --task {} --steps {} --delay {}{}\n", task,
             steps, delay_s, retry ? " --retry" : "");
  return 0;
}

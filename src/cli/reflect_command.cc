#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "cli/env_options.h"
#include "core/config.h"
#include "core/error.h"
#include "feedback/feedback_log.h"
#include "feedback/reflect_episode.h"

namespace lagea::cli {
namespace {

void print(const feedback::Delivery& d) {
  const auto& r = d.result;
  for (const auto& e : r.provenance.validation_errors) std::cout << "rejected " << e << "\n";
  if (!r.ok()) return;  // the caller reports the failure
  if (!r.free_text.empty()) {
    std::cout << r.free_text << "\n";
  } else {
    const auto& x = *r.reflection;
    std::cout << fmt::format("{} ({}, confidence {:.2f}): {}\n", x.primary_error.code, x.outcome,
                             x.confidence, x.primary_error.explanation)
              << fmt::format("secondary: [{}]  key frames: [{}]\n",
                             fmt::join(x.secondary_factors, ", "),
                             fmt::join(x.key_frame_indices, ", "))
              << "fix: " << x.suggested_fix << "\nsummary: " << x.summary << "\n";
  }
}

}  // namespace

Command reflect_command() {
  return {"reflect", "run one episode and print its reflection (checks a VLM server before a run)",
          [](CLI::App& sub) {
            struct Options {
              feedback::ReflectOptions reflect;
              std::vector<std::string> sets;
            };
            auto o = std::make_shared<Options>();
            add_env_options(sub, o->reflect.env);
            sub.add_option("--policy", o->reflect.policy, "expert or random")
                ->check(CLI::IsMember({"expert", "random"}))
                ->capture_default_str();
            sub.add_option("--vlm", o->reflect.feedback.vlm,
                           "builtin or openai:<base URL>, e.g. openai:http://127.0.0.1:8080/v1")
                ->capture_default_str();
            sub.add_option("--model", o->reflect.feedback.model, "model name for the server")
                ->capture_default_str();
            add_camera_option(sub, o->reflect.camera, "camera of the frames sent");
            sub.add_option("--set", o->sets,
                           "feedback config override key=value (repeatable), e.g. mode=freeform, "
                           "http.api_key_env=OPENAI_API_KEY, critic.noise=0.2");
            return [o]() -> nlohmann::json {
              apply_overrides(o->reflect.feedback, o->sets);
              o->reflect.on_attempt = [](const std::string& line) {
                std::cerr << "reflect: " << line << std::endl;  // as it happens
              };
              feedback::Delivery d = feedback::reflect_episode(o->reflect);
              print(d);
              const auto& p = d.result.provenance;
              std::cerr << fmt::format("{}: {} from {} ({}) after {} attempt(s) in {:.2f} s\n",
                                       d.task, d.result.ok() ? "reflection" : "NO FEEDBACK",
                                       p.source, p.model, p.attempts, p.latency_s);
              // a server check that got no reflection must fail the command (exit 2)
              if (!d.result.ok()) fail("no feedback from {}: {}", p.source, d.result.failure);
              return nlohmann::json(feedback::delivery_json(d));
            };
          }};
}

}  // namespace lagea::cli

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/command.h"
#include "cli/env_options.h"
#include "core/config.h"
#include "core/error.h"
#include "core/files.h"
#include "encoders/probe.h"
#include "encoders/threads.h"
#include "tasks/registry.h"

namespace lagea::cli {
namespace {

struct ProbeOptions {
  encoders::ProbeConfig probe;
  std::vector<std::string> specs = {"pixels", "randconv", "histogram"};
  std::vector<std::string> sets;  // image-encoder config overrides
  int threads = 2;                // the probe has both cores to itself
  std::string curves;             // CSV of every frame's goal similarity; empty: none
};

constexpr const char* kCurvesHeader = "task,encoder,policy,episode,step,similarity,success\n";

// A missing directory fails before the rendering, and leaves any existing file as it was.
void check_curves_directory(const std::filesystem::path& curves) {
  const auto dir = std::filesystem::absolute(curves).parent_path();
  if (!std::filesystem::is_directory(dir)) {
    fail("--curves '{}': directory '{}' does not exist", curves.string(), dir.string());
  }
}

// One CSV row per frame: the similarity curves a score summarises, for plotting and diagnosis.
std::string curve_rows(const std::string& task, const encoders::ProbeScore& s,
                       const encoders::ProbeData& data) {
  std::string rows;
  auto append = [&](const char* policy, const std::vector<std::vector<double>>& sims,
                    const std::vector<encoders::ProbeEpisode>& episodes) {
    for (size_t e = 0; e < sims.size(); ++e) {
      for (size_t t = 0; t < sims[e].size(); ++t) {
        rows += fmt::format("{},{},{},{},{},{:.6f},{}\n", task, s.spec, policy, e, t, sims[e][t],
                            episodes[e].success[t] ? 1 : 0);
      }
    }
  };
  append("expert", s.expert_similarity, data.expert);
  append("random", s.random_similarity, data.random);
  return rows;
}

nlohmann::json to_json(const encoders::ProbeScore& s) {
  return {{"spec", s.spec},
          {"dim", s.dim},
          {"spearman", s.spearman},
          {"spearman_min", s.spearman_min},
          {"auc", s.auc},
          {"ms_per_frame", s.ms_per_frame},
          {"cpu_ms_per_frame", s.cpu_ms_per_frame},
          {"frames", s.frames}};
}

// Records one task's episodes and scores every encoder on them; prints a table.
nlohmann::json probe_task(const ProbeOptions& o, const std::string& task,
                          std::vector<std::unique_ptr<encoders::ImageEncoder>>& encoders,
                          std::string& curves) {
  encoders::ProbeConfig config = o.probe;
  config.env.task = task;
  const auto data = encoders::record_probe(config, o.threads);
  std::cout << fmt::format("{} ({}, {} usable episodes, {} skipped, render {:.2f} ms/frame)\n",
                           task, config.env.variant, data.goals.size(), data.skipped,
                           data.render_ms_per_frame);
  std::cout << fmt::format("  {:<28} {:>6} {:>9} {:>8} {:>7} {:>9} {:>9}\n", "encoder", "dim",
                           "spearman", "(min)", "auc", "ms/frame", "cpu ms");
  nlohmann::json scores = nlohmann::json::array();
  for (auto& encoder : encoders) {
    const auto s = encoders::score_encoder(*encoder, data);
    std::cout << fmt::format("  {:<28} {:>6} {:>9.3f} {:>8.3f} {:>7.3f} {:>9.3f} {:>9.3f}\n",
                             s.spec, s.dim, s.spearman, s.spearman_min, s.auc, s.ms_per_frame,
                             s.cpu_ms_per_frame);
    scores.push_back(to_json(s));
    if (!o.curves.empty()) curves += curve_rows(task, s, data);
  }
  return {{"task", task},
          {"variant", config.env.variant},
          {"episodes", data.goals.size()},
          {"skipped", data.skipped},
          {"render_ms_per_frame", data.render_ms_per_frame},
          {"encoders", scores}};
}

// Means over tasks per encoder, printed and returned.
nlohmann::json summarise(const nlohmann::json& tasks) {
  nlohmann::json mean = nlohmann::json::object();
  for (const auto& t : tasks) {
    for (const auto& s : t["encoders"]) {
      auto& m = mean[s["spec"].get<std::string>()];
      if (m.is_null()) {
        m = {{"spearman", 0.0}, {"auc", 0.0}, {"ms_per_frame", 0.0}, {"cpu_ms_per_frame", 0.0}};
      }
      for (const char* key : {"spearman", "auc", "ms_per_frame", "cpu_ms_per_frame"}) {
        m[key] = m[key].get<double>() + s[key].get<double>() / tasks.size();
      }
    }
  }
  std::cout << fmt::format("mean over {} task(s):\n", tasks.size());
  for (const auto& [spec, m] : mean.items()) {
    std::cout << fmt::format("  {:<28} spearman {:.3f}  auc {:.3f}  {:.3f} ms/frame ({:.3f} cpu)\n",
                             spec, m["spearman"].get<double>(), m["auc"].get<double>(),
                             m["ms_per_frame"].get<double>(), m["cpu_ms_per_frame"].get<double>());
  }
  return mean;
}

}  // namespace

Command probe_encoder_command() {
  return {"probe-encoder",
          "score image encoders: goal-similarity vs expert progress, success AUC, ms per frame",
          [](CLI::App& sub) {
            auto o = std::make_shared<ProbeOptions>();
            add_env_options(sub, o->probe.env);
            sub.add_option("--image-encoder", o->specs,
                           "encoder spec, repeatable: pixels, randconv, histogram, "
                           "torchscript:FILE, fitted:FILE")
                ->capture_default_str();
            sub.add_option("--episodes", o->probe.episodes, "expert and random episodes each")
                ->capture_default_str();
            sub.add_option("--size", o->probe.size, "rendered frame side in pixels")
                ->capture_default_str();
            add_camera_option(sub, o->probe.camera, "camera name");
            sub.add_option("--threads", o->threads,
                           "libtorch threads, and threads rendering episodes")
                ->capture_default_str();
            sub.add_option("--curves", o->curves,
                           "write every frame's goal similarity to this CSV (task, encoder, "
                           "policy, episode, step, similarity, success)");
            sub.add_option("--set", o->sets,
                           "image encoder config override key=value, e.g. "
                           "pixels.preprocess.size=32");
            sub.footer("--task all probes every registered task, --task FAMILY each of its tasks.");
            return [o]() -> nlohmann::json {
              encoders::set_torch_threads(o->threads);
              std::vector<std::unique_ptr<encoders::ImageEncoder>> encoders;
              for (const auto& spec : o->specs) {
                encoders::ImageEncoderConfig config;
                apply_overrides(config, o->sets);
                config.spec = spec;
                encoders.push_back(encoders::make_image_encoder(config));
              }
              const auto tasks = lagea::tasks::tasks_named(o->probe.env.task);
              std::string curves = kCurvesHeader;
              if (!o->curves.empty()) check_curves_directory(o->curves);
              nlohmann::json results = nlohmann::json::array();
              for (const auto& task : tasks) {
                results.push_back(probe_task(*o, task, encoders, curves));
              }
              if (!o->curves.empty()) {
                write_file_atomic(o->curves, curves);
                std::cout << fmt::format("wrote {}\n", o->curves);
              }
              return {{"tasks", results}, {"mean", summarise(results)}};
            };
          }};
}

}  // namespace lagea::cli

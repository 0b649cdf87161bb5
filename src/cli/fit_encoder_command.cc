#include <fmt/format.h>

#include "cli/command.h"
#include "cli/env_options.h"
#include "core/config.h"
#include "encoders/fit_encoder.h"
#include "encoders/threads.h"
#include "tasks/registry.h"

namespace lagea::cli {
namespace {

struct FitOptions {
  encoders::FitConfig fit;
  std::string out;
  std::vector<std::string> sets;  // FitConfig overrides
  int threads = 2;                // the fit has both cores to itself
};

void print_summary(const encoders::FitReport& r, const std::string& out) {
  const encoders::ProbeMeans m = encoders::mean_probe(r.metadata.at("probe"));
  fmt::print(
      "mean over {} task(s), held-out seeds: fitted spearman {:.3f} auc {:.3f}; pixels spearman "
      "{:.3f} auc {:.3f}\nrender {:.0f} s, fit {:.0f} s, probe {:.0f} s\nwrote {} and {}.json "
      "(use it: --image-encoder fitted:{})\n",
      r.probe.size(), m.fitted_spearman, m.fitted_auc, m.pixels_spearman, m.pixels_auc, r.render_s,
      r.fit_s, r.probe_s, out, out, out);
}

}  // namespace

Command fit_encoder_command() {
  return {
      "fit-encoder",
      "fit the built-in CNN image encoder on scripted-expert videos (LIV objective) and "
      "probe it on held-out seeds",
      [](CLI::App& sub) {
        auto o = std::make_shared<FitOptions>();
        add_env_options(sub, o->fit.data.env);
        add_camera_option(sub, o->fit.data.camera, "camera the frames are rendered from");
        sub.add_option("--episodes", o->fit.data.episodes,
                       "expert and random training episodes per task (seeds --seed ...)")
            ->capture_default_str();
        sub.add_option("--size", o->fit.data.size, "frame side in pixels")->capture_default_str();
        sub.add_option("--steps", o->fit.steps, "Adam updates")->capture_default_str();
        sub.add_option("--probe-episodes", o->fit.probe_episodes,
                       "held-out episodes per task probed afterwards (seeds 0 ...)")
            ->capture_default_str();
        sub.add_option("--out", o->out, "TorchScript file to write (and FILE.json)")->required();
        sub.add_option("--threads", o->threads, "libtorch threads, and threads rendering episodes")
            ->capture_default_str();
        sub.add_option("--set", o->sets,
                       "fit config override key=value, e.g. language_weight=0 (see "
                       "docs/encoders.md)");
        sub.footer(
            "--task T, a family (metaworld, fetch: one encoder for all its tasks) or all. "
            "Deterministic for a seed and a thread count.");
        return [o]() -> nlohmann::json {
          encoders::set_torch_threads(o->threads);
          apply_overrides(o->fit, o->sets);
          const auto tasks = tasks::tasks_named(o->fit.data.env.task);
          const auto report = encoders::fit_encoder(o->fit, tasks, o->out, stdout, o->threads);
          print_summary(report, o->out);
          return {
              {"out", o->out},
              {"tasks", tasks},
              {"probe", report.metadata["probe"]},  // as FILE.json has it
              {"seconds",
               {{"render", report.render_s}, {"fit", report.fit_s}, {"probe", report.probe_s}}}};
        };
      }};
}

}  // namespace lagea::cli

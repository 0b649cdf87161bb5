// Physics and rendering throughput (issue #2).
//   build/bench/sim_render_bench [--scene FILE.xml] [--camera NAME] [google-benchmark flags]
// Prints our stepping path (sim::Physics::step, frame skip 5) against raw mj_step on the same
// model in the same run, the ratio, and the off-screen frame time at 84, 128 and 224 px.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <string>

#include "render/gl_context.h"
#include "render/renderer.h"
#include "sim/physics.h"

namespace {

std::string scene_path;
std::string camera = "corner2";
constexpr int kFrameSkip = 5;

void BM_RawMjStep(benchmark::State& state) {
  auto model = lagea::sim::load_model_file(scene_path);
  auto data = lagea::sim::make_data(model.get());
  for (auto _ : state) {
    for (int i = 0; i < kFrameSkip; ++i) mj_step(model.get(), data.get());
    if (data->time > 5) mj_resetData(model.get(), data.get());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PhysicsStep(benchmark::State& state) {
  auto physics = lagea::sim::Physics(lagea::sim::load_model_file(scene_path));
  for (auto _ : state) {
    physics.step(kFrameSkip);
    if (physics.data()->time > 5) mj_resetData(physics.model(), physics.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_RenderFrame(benchmark::State& state) {
  auto physics = lagea::sim::Physics(lagea::sim::load_model_file(scene_path));
  lagea::render::Renderer renderer(physics.shared_model());
  lagea::render::Image image;
  const int size = static_cast<int>(state.range(0));
  renderer.render(physics.data(), camera, size, size, image);  // warm the buffers
  for (auto _ : state) renderer.render(physics.data(), camera, size, size, image);
  state.SetLabel(renderer.backend());
}

BENCHMARK(BM_RawMjStep)->MinTime(1.0);
BENCHMARK(BM_PhysicsStep)->MinTime(1.0);
BENCHMARK(BM_RenderFrame)->Arg(84)->Arg(128)->Arg(224)->Unit(benchmark::kMillisecond);

// Remembers each run's time per iteration so the ratio can be printed after the table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) seconds[run.run_name.function_name] = run.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> seconds;
};

std::string default_scene() {
  for (const char* candidate : {LAGEA_SCENE_DIR "/metaworld/reach.xml",
                                LAGEA_SCENE_DIR "/../../shared/assets/metaworld_v2/sawyer_xyz/"
                                                "sawyer_reach_v2.xml"}) {
    if (std::filesystem::exists(candidate)) return candidate;
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  lagea::render::rasterize_on_calling_thread();  // as the lagea CLI renders
  scene_path = default_scene();
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--scene" && i + 1 < argc)
      scene_path = argv[++i];
    else if (arg == "--camera" && i + 1 < argc)
      camera = argv[++i];
    else
      rest.push_back(argv[i]);
  }
  if (scene_path.empty()) {
    fmt::print(stderr, "no scene found; pass --scene FILE.xml\n");
    return 2;
  }
  fmt::print("scene: {}\ncamera: {}\n", scene_path, camera);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  double raw = reporter.seconds["BM_RawMjStep"];
  double ours = reporter.seconds["BM_PhysicsStep"];
  if (raw > 0 && ours > 0) {
    fmt::print(
        "env steps/s (frame skip {}): raw mj_step {:.0f}, sim::Physics {:.0f}, "
        "ratio ours/raw = {:.3f} (goal >= 0.9)\n",
        kFrameSkip, 1e9 / raw, 1e9 / ours, raw / ours);
  }
  benchmark::Shutdown();
  return 0;
}

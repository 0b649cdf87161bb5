#include "experiments/report_viewpoints.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/report_scores.h"

namespace lagea::experiments {
namespace {

// The trained arm's runs once as trained and once per held-out camera: an evaluation at another
// camera runs the very same episodes (see the section's text), so these are its scores.
Benchmark zero_shot_benchmark(const Benchmark& b) {
  Benchmark z = b;
  z.methods = {b.zero_shot_arm + " (trained)"};
  for (const auto& camera : b.zero_shot_cameras) z.methods.push_back(camera + " (zero-shot)");
  z.runs.clear();
  for (const auto& r : b.runs) {
    if (r.outcome.run.method != b.zero_shot_arm) continue;
    for (const auto& label : z.methods) {
      z.runs.push_back(r);
      z.runs.back().outcome.run.method = label;
    }
  }
  return z;
}

}  // namespace

std::vector<Block> viewpoint_section(const Benchmark& b) {
  if (b.zero_shot_arm.empty()) return {};
  return {
      Heading{2, "Viewpoint robustness"},
      Paragraph{
          "Why the camera only reaches learning through the shaping and the VLM: the policy "
          "(SAC's actor and critics) acts on the task's state vector, never on pixels, and an "
          "episode's success is read from simulator state. A camera therefore changes only the "
          "frames that the method turns into reward: the goal image and the frames the image "
          "encoder embeds for the goal-similarity shaping and the alignment heads, the key frames "
          "chosen from that similarity, and the frames the VLM reflects on (`frames.camera`). The "
          "success table above has one arm per camera, each trained with that camera as its "
          "shaping/VLM camera: that is what measures a camera's effect here."},
      Paragraph{fmt::format(
          "The paper's zero-shot evaluation (trained at {}, evaluated at {}): evaluating the {}-"
          "trained policy with another camera runs the very same episodes, since the camera feeds "
          "nothing the policy or the success check reads, so each held-out column equals the "
          "trained one by construction. It is shown in the paper's layout, not as a measurement "
          "of robustness.",
          b.zero_shot_arm, fmt::join(b.zero_shot_cameras, ", "), b.zero_shot_arm)},
      Paragraph{protocol_label(Protocol::final_step) + ", %:"},
      success_table(zero_shot_benchmark(b), Protocol::final_step)};
}

}  // namespace lagea::experiments

// drawer-close-v2: the drawer starts 0.15 out; push it in until the reported handle point
// (drawer_link + (0, -0.16, 0.05)) is within 0.065 of the goal, cabinet + (0, -0.16, 0.09).
// The object quaternion slot stays zero, as upstream.
#include "tasks/metaworld/drawer_task.h"

namespace lagea::tasks {
namespace {

constexpr double kThreshold = 0.065;
constexpr double kStart = -0.15;    // upstream: the drawer starts pulled out
constexpr double kHover = 0.11;     // pads clear the drawer's top edge
constexpr double kFront = 0.06;     // line up this far in front of the handle point
constexpr double kContact = 0.027;  // tcp to handle point when the probe touches our bar

class DrawerClose final : public mw::DrawerTask {
 public:
  DrawerClose()
      : DrawerTask({.name = "drawer-close-v2",
                    .family = mw::kFamily,
                    .instruction = "Push and close a drawer.",
                    .scene = "metaworld/drawer.xml",
                    .upstream_scene = "sawyer_drawer.xml",
                    .hand_init_pos = {0, 0.6, 0.2}},
                   {0.0, -0.16, 0.09}, kStart, 0.05) {}

  // Upstream's drawer-close observation leaves the quaternion slots zero.
  std::array<double, 4> object_quat(const Scene&) const override { return {}; }
  bool success(const Scene& scene, const Configuration& config) const override {
    return mw::distance(object_pos(scene), config.goal) <= kThreshold;
  }

  // Closed fingers make a probe: line up in front of the handle, drop to its height, push it in,
  // aiming the handle point at the goal's y, 1 cm past closed (a fixed target, so the end stop is
  // pressed, not chased).
  Action expert(const Scene& scene, const Configuration& config) const override {
    const Vec3 tcp = scene.embodiment->tcp(*scene.physics);
    const Vec3 h = handle(scene);
    const Vec3 front = {h[0], h[1] - kFront, h[2]};
    const double ahead = h[1] - tcp[1];
    const bool pushing = std::abs(tcp[0] - h[0]) < 0.02 && std::abs(tcp[2] - h[2]) < 0.025 &&
                         ahead > 0.01 && ahead < 0.08;
    if (pushing) return mw::steer(scene, {h[0], config.goal[1] - kContact, h[2]}, 1.0f);
    return mw::descend_onto(scene, front, kHover, 1.0f);
  }
};

}  // namespace

std::unique_ptr<Task> make_drawer_close() { return std::make_unique<DrawerClose>(); }

}  // namespace lagea::tasks

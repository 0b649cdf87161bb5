// drawer-open-v2: pull the drawer out until the handle point is within 0.03 of the goal,
// cabinet + (0, -0.36, 0.09). Object: the handle point and drawer_link's (w, x, y, z) orientation.
#include "tasks/metaworld/drawer_task.h"

namespace lagea::tasks {
namespace {

constexpr double kThreshold = 0.03;
constexpr double kHover = 0.1;       // pads clear the bar by 4 cm
constexpr double kAimY = 0.005;      // between our bar (at the handle point) and upstream's (+0.01)
constexpr double kContact = 0.035;   // tcp in front of our bar when the rear pad pulls it
constexpr double kOvershoot = 0.01;  // pull the handle this far past the goal (our end stop)

class DrawerOpen final : public mw::DrawerTask {
 public:
  DrawerOpen()
      : DrawerTask({.name = "drawer-open-v2",
                    .family = mw::kFamily,
                    .instruction = "Open a drawer.",
                    .scene = "metaworld/drawer.xml",
                    .upstream_scene = "sawyer_drawer.xml",
                    .hand_init_pos = {0, 0.6, 0.2}},
                   {0.0, -0.36, 0.09}, 0.0, 0.0) {}

  bool success(const Scene& scene, const Configuration& config) const override {
    return mw::distance(object_pos(scene), config.goal) <= kThreshold;
  }

  // With the gripper open, lower the pads either side of the bar, then pull: the rear pad
  // hooks the bar. No grasp, so nothing can slip. The pull target is fixed (past the goal), not
  // relative to the handle: chasing the handle would drag it deep into the soft end stop.
  Action expert(const Scene& scene, const Configuration& config) const override {
    const Vec3 tcp = scene.embodiment->tcp(*scene.physics);
    const Vec3 h = handle(scene);
    const Vec3 aim = {h[0], h[1] + kAimY, h[2]};
    const double behind = h[1] - tcp[1];
    const bool hooked = std::abs(tcp[0] - h[0]) < 0.02 && std::abs(tcp[2] - h[2]) < 0.025 &&
                        behind > -0.03 && behind < 0.05;
    if (hooked) {
      return mw::steer(scene, {h[0], config.goal[1] - kOvershoot - kContact, h[2]}, -1.0f);
    }
    return mw::descend_onto(scene, aim, kHover, -1.0f);
  }
};

}  // namespace

std::unique_ptr<Task> make_drawer_open() { return std::make_unique<DrawerOpen>(); }

}  // namespace lagea::tasks

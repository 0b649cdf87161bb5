// button-press-topdown-v2: press the button down until its top is within 2.4 cm of the `hole`
// site's height. As upstream, the button's position is its body origin + 0.193 m in z (the top of
// the button head at rest).
#include <cmath>

#include "tasks/metaworld/common.h"

namespace lagea::tasks {
namespace {

constexpr Vec3 kBoxLow = {-0.1, 0.8, 0.115};
constexpr Vec3 kBoxHigh = {0.1, 0.9, 0.115};
constexpr double kButtonTop = 0.193;  // upstream offset from the button body to its top
constexpr double kPadReach = 0.045;   // finger pads extend this far below the tcp

class ButtonPressTopdown final : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  void bind(const sim::Physics& physics) override {
    box_ = physics.body_id("box");
    button_ = physics.body_id("button");
    hole_ = physics.site_id("hole");
  }
  Configuration sample(Rng& rng) const override {
    return {.object = mw::uniform(rng, kBoxLow, kBoxHigh)};
  }
  void place(Scene& scene, Configuration& config) const override {
    mw::set_body_position(scene, box_, config.object);
    scene.physics->forward();
    config.goal = scene.physics->site_pos(hole_);
  }
  Vec3 object_pos(const Scene& scene) const override {
    Vec3 p = scene.physics->body_pos(button_);
    p[2] += kButtonTop;
    return p;
  }
  std::array<double, 4> object_quat(const Scene& scene) const override {
    return scene.physics->body_quat(button_);
  }
  bool success(const Scene& scene, const Configuration& config) const override {
    return std::abs(object_pos(scene)[2] - config.goal[2]) <= 0.024;
  }

  // Rise above the box, centre over the button, then push with closed fingers to 1 cm above the
  // goal height (an absolute target: the hand never fights the end stop).
  Action expert(const Scene& scene, const Configuration& config) const override {
    const Vec3 tcp = scene.embodiment->tcp(*scene.physics);
    const Vec3 button = object_pos(scene);
    const double hover = button[2] + kPadReach + 0.03;
    if (mw::xy_distance(tcp, button) > 0.01) {
      if (tcp[2] < hover - 0.05) return mw::move(tcp, {tcp[0], tcp[1], hover}, 1.0f);
      return mw::move(tcp, {button[0], button[1], hover}, 1.0f);
    }
    return mw::move(tcp, {button[0], button[1], config.goal[2] + 0.01 + kPadReach}, 1.0f);
  }

 private:
  TaskInfo info_{.name = "button-press-topdown-v2",
                 .family = mw::kFamily,
                 .instruction = "Press a button from the top.",
                 .scene = "metaworld/button_press_topdown.xml",
                 .upstream_scene = "sawyer_button_press_topdown.xml",
                 .hand_init_pos = {0, 0.4, 0.2}};
  int box_ = -1, button_ = -1, hole_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_button_press_topdown() { return std::make_unique<ButtonPressTopdown>(); }

}  // namespace lagea::tasks

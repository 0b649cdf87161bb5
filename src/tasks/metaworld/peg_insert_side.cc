// peg-insert-side-v2: grasp the peg lying on the table and push its head into the side hole of
// the box: weighted distance |(pegHead - goal) * (1, 2, 2)| <= 0.07, goal = box + (0.03, 0, 0.13).
#include "core/error.h"
#include "tasks/metaworld/common.h"

namespace lagea::tasks {
namespace {

constexpr Vec3 kPegLow = {0.0, 0.5, 0.02};
constexpr Vec3 kPegHigh = {0.2, 0.7, 0.02};
constexpr Vec3 kBoxLow = {-0.35, 0.4, -0.001};
constexpr Vec3 kBoxHigh = {-0.25, 0.7, 0.001};
constexpr Vec3 kGoalOffset = {0.03, 0.0, 0.13};
constexpr double kMinSeparation = 0.1;  // upstream rejection: peg-box xy distance
constexpr double kOpeningFace = 0.07;   // the hole's opening lies this far beyond goal x

class PegInsertSide final : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  void bind(const sim::Physics& physics) override {
    peg_ = physics.body_id("peg");
    joint_ = physics.model()->body_jntadr[peg_];
    if (joint_ < 0 || physics.model()->jnt_type[joint_] != mjJNT_FREE) {
      fail("body 'peg' needs a free joint");
    }
    box_ = physics.body_id("box");
    head_ = physics.site_id("pegHead");
    grasp_ = physics.site_id("pegGrasp");
    goal_site_ = physics.site_id("goal");
  }
  Configuration sample(Rng& rng) const override {
    Configuration c;
    do {
      c.object = mw::uniform(rng, kPegLow, kPegHigh);
      c.extra = mw::uniform(rng, kBoxLow, kBoxHigh);
    } while (mw::xy_distance(c.object, c.extra) < kMinSeparation);
    c.goal = mw::add(c.extra, kGoalOffset);
    return c;
  }
  void place(Scene& scene, Configuration& config) const override {
    mw::set_free_position(scene, joint_, config.object);
    mw::set_body_position(scene, box_, config.extra);
    mw::set_site_position(scene, goal_site_, config.goal);
    scene.physics->forward();
  }
  Vec3 object_pos(const Scene& scene) const override { return scene.physics->site_pos(grasp_); }
  std::array<double, 4> object_quat(const Scene& scene) const override {
    return mw::xyzw(mw::site_quat(*scene.physics, grasp_));
  }
  int grasp_body() const override { return peg_; }

  bool success(const Scene& scene, const Configuration& config) const override {
    const Vec3 d = mw::sub(scene.physics->site_pos(head_), config.goal);
    return mw::norm({d[0], 2 * d[1], 2 * d[2]}) <= 0.07;
  }

  // Grasp at pegGrasp, lift the head to the hole's height in front of the opening, then push it in.
  Action expert(const Scene& scene, const Configuration& config) const override {
    const sim::Physics& p = *scene.physics;
    const Vec3 tcp = scene.embodiment->tcp(p);
    const Vec3 grasp = object_pos(scene);
    const Vec3 peg = p.body_pos(peg_);
    // Closed on the peg: the pads stop at its 3 cm width, well before fully closed (0.3).
    const bool held = mw::distance(tcp, grasp) < 0.04 && scene.embodiment->opening(p) < 0.6;
    if (!held) return approach(tcp, grasp, peg);
    const Vec3 head = p.site_pos(head_);
    const Vec3 goal = config.goal;
    const bool aligned = std::abs(head[1] - goal[1]) < 0.01 && std::abs(head[2] - goal[2]) < 0.01;
    const bool inside = head[0] < goal[0] + kOpeningFace;
    if (aligned || inside) return mw::move(head, {goal[0] - 0.01, goal[1], goal[2]}, 1.0f);
    return mw::move(head, {std::max(head[0], goal[0] + kOpeningFace + 0.04), goal[1], goal[2]},
                    1.0f);
  }

 private:
  static Action approach(const Vec3& tcp, const Vec3& grasp, const Vec3& peg) {
    const Vec3 target = {grasp[0], grasp[1], peg[2]};
    if (mw::xy_distance(tcp, target) > 0.015) {
      return mw::move(tcp, {target[0], target[1], peg[2] + 0.1}, -1.0f);
    }
    if (tcp[2] - peg[2] > 0.04) return mw::move(tcp, {target[0], target[1], peg[2] - 0.02}, -1.0f);
    return mw::move(tcp, tcp, 1.0f);  // close; `held` turns true once the pads have closed
  }

  TaskInfo info_{.name = "peg-insert-side-v2",
                 .family = mw::kFamily,
                 .instruction = "Insert the peg into the side hole.",
                 .scene = "metaworld/peg_insert_side.xml",
                 .upstream_scene = "sawyer_peg_insertion_side.xml",
                 .hand_init_pos = {0, 0.6, 0.2},
                 .needs_grasp = true};
  int peg_ = -1, joint_ = -1, box_ = -1, head_ = -1, grasp_ = -1, goal_site_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_peg_insert_side() { return std::make_unique<PegInsertSide>(); }

}  // namespace lagea::tasks

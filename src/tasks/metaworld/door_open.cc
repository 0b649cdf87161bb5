// door-open-v2: swing the safe's door open until the handle is within 0.08 (in x) of the goal,
// door + (-0.3, -0.45, 0). The observation's object is geom `handle` (position, and orientation
// as (x, y, z, w)); the door starts closed (`doorjoint` = 0).
#include <cmath>

#include "tasks/metaworld/articulated.h"

namespace lagea::tasks {
namespace {

constexpr Vec3 kDoorLow = {0.0, 0.85, 0.15};
constexpr Vec3 kDoorHigh = {0.1, 0.95, 0.15};
constexpr Vec3 kGoalOffset = {-0.3, -0.45, 0.0};
constexpr double kThreshold = 0.08;

// The expert works in the door frame: s along the closed door from the hinge, n its normal
// (negative towards the robot, positive into the safe), rotated with the door. It pulls the door
// open by hooking the closed fingers behind the handle bar until the hand box (y >= 0.4) gets in
// the way, lifts over the door's top edge and pushes its inside face on to the goal angle.
constexpr double kHookAlongBar = 0.02;  // hook this far out along the bar from its centre
constexpr double kHookGap = 0.055;      // hook this far behind the bar's centre, towards the door
constexpr double kInsideN = 0.08;       // drop this far off the inside face (upstream's wrist
                                        // is wider than the fingers and must clear the door)
constexpr double kPushN = 0.028;        // push point off the face: the probe's half-width
constexpr double kInsideS = 0.65;       // push the inside face at this fraction of the handle's s
constexpr double kSwitchAngle = -0.75;  // hook until here, then push from inside
constexpr double kLeadArc = 0.05;       // the target runs this far ahead along the door's arc
constexpr double kHover = 0.12;         // above the handle, clear of the bar
constexpr double kOverDoor = 0.21;      // above the handle's height, clear of the door's top

class DoorOpen final : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  void bind(const sim::Physics& physics) override {
    door_ = physics.body_id("door");
    joint_ = physics.joint_id("doorjoint");
    handle_ = physics.geom_id("handle");
    goal_site_ = physics.site_id("goal");
    // The handle's place in the door frame, read once with the door closed.
    const double* h = physics.data()->geom_xpos + 3 * handle_;
    const double* a = physics.data()->xanchor + 3 * joint_;
    const double angle = physics.data()->qpos[physics.model()->jnt_qposadr[joint_]];
    handle_s_ = std::cos(angle) * (h[0] - a[0]) + std::sin(angle) * (h[1] - a[1]);
    handle_n_ = -std::sin(angle) * (h[0] - a[0]) + std::cos(angle) * (h[1] - a[1]);
  }
  Configuration sample(Rng& rng) const override {
    Configuration c{.object = mw::uniform(rng, kDoorLow, kDoorHigh)};
    c.goal = mw::add(c.object, kGoalOffset);
    return c;
  }
  void place(Scene& scene, Configuration& config) const override {
    mw::set_body_position(scene, door_, config.object);
    mw::set_site_position(scene, goal_site_, config.goal);
    mw::set_joint(scene, joint_, 0.0);
    scene.physics->forward();
  }
  Vec3 object_pos(const Scene& scene) const override {
    const double* p = scene.physics->data()->geom_xpos + 3 * handle_;
    return {p[0], p[1], p[2]};
  }
  std::array<double, 4> object_quat(const Scene& scene) const override {
    std::array<double, 4> q;
    mju_mat2Quat(q.data(), scene.physics->data()->geom_xmat + 9 * handle_);
    return mw::xyzw(q);
  }
  bool success(const Scene& scene, const Configuration& config) const override {
    return std::abs(object_pos(scene)[0] - config.goal[0]) <= kThreshold;
  }
  Action expert(const Scene& scene, const Configuration& config) const override;

 private:
  struct Frame {
    Vec3 hinge;
    double angle;
    // World point of door-frame (s, n) at door angle `at`, height z.
    Vec3 world(double s, double n, double at, double z) const {
      return {hinge[0] + s * std::cos(at) - n * std::sin(at),
              hinge[1] + s * std::sin(at) + n * std::cos(at), z};
    }
    // Door-frame (s, n) of a world point at the current angle.
    std::array<double, 2> local(const Vec3& p) const {
      const double dx = p[0] - hinge[0], dy = p[1] - hinge[1];
      return {std::cos(angle) * dx + std::sin(angle) * dy,
              -std::sin(angle) * dx + std::cos(angle) * dy};
    }
  };
  Frame frame(const Scene& scene) const {
    const mjData* d = scene.physics->data();
    const double* a = d->xanchor + 3 * joint_;
    return {{a[0], a[1], a[2]}, d->qpos[scene.model->jnt_qposadr[joint_]]};
  }
  // The door angle that puts the handle's x on the goal's: s cos(t) - n sin(t) = goal - hinge.
  double goal_angle(const Frame& f, const Configuration& config) const {
    const double r = std::hypot(handle_s_, handle_n_);
    const double c = std::clamp((config.goal[0] - f.hinge[0]) / r, -1.0, 1.0);
    return -std::acos(c) - std::atan2(handle_n_, handle_s_);
  }
  Action hook(const Scene& scene, const Frame& f, const Vec3& tcp, double z) const;
  Action push_inside(const Frame& f, const Scene& scene, double target_angle, double z) const;

  TaskInfo info_{.name = "door-open-v2",
                 .family = mw::kFamily,
                 .instruction = "Open a door with a revolving joint.",
                 .scene = "metaworld/door_open.xml",
                 .upstream_scene = "sawyer_door_pull.xml",
                 .hand_init_pos = {0, 0.6, 0.2}};
  int door_ = -1, joint_ = -1, handle_ = -1, goal_site_ = -1;
  double handle_s_ = 0, handle_n_ = 0;
};

// Hook phase: hover over the gap between bar and door, drop into it, then drag the bar round.
Action DoorOpen::hook(const Scene& scene, const Frame& f, const Vec3& tcp, double z) const {
  const double s = handle_s_ + kHookAlongBar, n = handle_n_ + kHookGap;
  const auto [ts, tn] = f.local(tcp);
  const bool hooked =
      std::abs(ts - s) < 0.04 && tn > handle_n_ + 0.01 && tn < 0.0 && std::abs(tcp[2] - z) < 0.025;
  if (hooked) return mw::steer(scene, f.world(s, n, f.angle - kLeadArc / s, z), 1.0f);
  return mw::descend_onto(scene, f.world(s, n, f.angle, z), kHover, 1.0f);
}

// Push phase: press the door's inside face round to `target_angle`, never beyond it.
Action DoorOpen::push_inside(const Frame& f, const Scene& scene, double target_angle,
                             double z) const {
  const double s = kInsideS * handle_s_;
  const double at = std::max(f.angle - kLeadArc / s, target_angle);
  return mw::steer(scene, f.world(s, kPushN, at, z), 1.0f);
}

Action DoorOpen::expert(const Scene& scene, const Configuration& config) const {
  const Frame f = frame(scene);
  const Vec3 tcp = scene.embodiment->tcp(*scene.physics);
  const double z = object_pos(scene)[2];
  const double tn = f.local(tcp)[1];
  // Any probe centre more than its half-width inside the door's mid-plane is on the inside.
  if (std::abs(tcp[2] - z) < 0.03 && tn > 0.015) {
    return push_inside(f, scene, goal_angle(f, config), z);
  }
  if (f.angle > kSwitchAngle) return hook(scene, f, tcp, z);
  return mw::descend_onto(scene, f.world(kInsideS * handle_s_, kInsideN, f.angle, z), kOverDoor,
                          1.0f);
}

}  // namespace

std::unique_ptr<Task> make_door_open() { return std::make_unique<DoorOpen>(); }

}  // namespace lagea::tasks

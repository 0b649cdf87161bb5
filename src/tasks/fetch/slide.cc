// FetchSlide-v4: strike the puck so that it slides to rest within 5 cm of a goal on the long
// low-friction table, mostly beyond the arm's reach; fingers blocked.
#include <algorithm>
#include <cmath>

#include "tasks/fetch/fetch_task.h"

namespace lagea::tasks {
namespace {

// Measured on both scene sets by poking a touching puck (see docs/tasks.md, Slide's expert).
constexpr double kBrake = 1.0;       // m/s^2: the table's friction 0.1 x g
constexpr double kPokeSpeed = 0.93;  // m/s the puck leaves a touching corner with per action unit
constexpr double kPokeLead = 0.075;  // s: the puck moves at its poke speed this long untouched
constexpr double kMinPoke = 0.3;     // action units: a weaker poke gives more than asked
// A strong poke: full strength from kRunUp back, then strength s for a step. The puck leaves at
// about kStrongBase + kStrongGain s (m/s), up to ~1.08 m/s, the most the arm gives it.
constexpr double kStrongBase = 0.277, kStrongGain = 0.78;
// The closed fingers' block, half sizes in world x and y (its corners strike the puck), and the
// puck's radius plus a 1 mm gap.
constexpr double kCornerX = 0.0135, kCornerY = 0.0149, kTouch = 0.0262;
constexpr double kHover = 0.06;         // m above the puck while travelling
constexpr double kStandOff = 0.012;     // m back from the touch point before closing in
constexpr double kPushHeight = 0.005;   // m above the puck's centre: the fingers clear the table
constexpr double kRunUp = 0.02;         // m: a strong poke starts this far back
constexpr double kCloseEnough = 0.005;  // m from the poke's start: close enough to poke
constexpr double kClearance = 0.06;     // m from the puck's centre: the fingers pass it
constexpr double kPushOnMargin = 0.2;   // m/s short of the plan: a strong poke's first step
constexpr double kMoving = 0.08;        // m/s: a puck this fast is gliding, hands off
constexpr int kSpareSteps = 1;  // steps between the puck coming to rest and the episode's end

double dot_xy(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1]; }
double cross_xy(const Vec3& a, const Vec3& b) { return a[0] * b[1] - a[1] * b[0]; }
Vec3 flat(Vec3 v) { return {v[0], v[1], 0}; }

// MuJoCo's default pyramidal friction cone brakes the larger of the puck's world-x/y velocity
// components first, then both at half the rate: released at (u, w), u >= w >= 0, the puck slides
// (u^2 + w^2) / 2a along u's axis and u w / a along w's, and rests after (u + w) / a seconds.
Vec3 glide(const Vec3& v) {
  const bool x_major = std::abs(v[0]) >= std::abs(v[1]);
  const double u = std::abs(v[x_major ? 0 : 1]), w = std::abs(v[x_major ? 1 : 0]);
  const double major = (u * u + w * w) / (2 * kBrake), minor = u * w / kBrake;
  return {std::copysign(x_major ? major : minor, v[0]),
          std::copysign(x_major ? minor : major, v[1]), 0};
}

// The release velocity whose glide is `d` (the inverse of glide()).
Vec3 release_velocity(const Vec3& d) {
  const double big = std::max(std::abs(d[0]), std::abs(d[1]));
  const double small = std::min(std::abs(d[0]), std::abs(d[1]));
  const double s = std::sqrt(2 * kBrake * (big + small)), t = std::sqrt(2 * kBrake * (big - small));
  const double u = (s + t) / 2, w = (s - t) / 2;
  const bool x_major = std::abs(d[0]) >= std::abs(d[1]);
  return {std::copysign(x_major ? u : w, d[0]), std::copysign(x_major ? w : u, d[1]), 0};
}

// The poke velocity that brings the puck to rest at `d`: its glide plus the lead it travels
// before braking (a fixed point: the lead is along the velocity sought).
Vec3 poke_velocity(const Vec3& d) {
  Vec3 v = release_velocity(d);
  for (int i = 0; i < 4; ++i) v = release_velocity(sub(d, scale(v, kPokeLead)));
  return v;
}

// Env steps from the poke until the puck rests.
double steps_to_rest(double speed, const Vec3& dir, double step_seconds) {
  return (kPokeLead + speed * (std::abs(dir[0]) + std::abs(dir[1])) / kBrake) / step_seconds;
}

struct Poke {
  Vec3 dir;      // unit, in the table's plane
  double speed;  // m/s the puck should leave with
  bool strong;   // faster than a poke from touching gives (see kStrongBase)
  // m back from the touch point where the poke starts
  double run_up() const { return strong ? kRunUp : 0.0; }
};

// The next poke for a puck resting at `puck`.
Poke plan(const Vec3& puck, const Vec3& goal) {
  const Vec3 d = flat(sub(goal, puck));
  const Vec3 v = poke_velocity(d);
  const double speed = norm(v);
  const bool strong = speed > kPokeSpeed;
  return {scale(v, 1 / speed), speed, strong};
}

// Whether the fingers moving straight from `from` to `to` keep clear of the puck.
bool clear_of(const Vec3& puck, const Vec3& from, const Vec3& to) {
  const Vec3 path = flat(sub(to, from)), off = flat(sub(puck, from));
  const double along =
      std::clamp(dot_xy(off, path) / std::max(dot_xy(path, path), 1e-12), 0.0, 1.0);
  return norm(sub(off, scale(path, along))) > kClearance;
}

// Where the grip touches the puck at `puck` with the corner that pokes it along `dir`.
Vec3 touch_point(const Vec3& puck, const Vec3& dir) {
  const Vec3 corner = {std::copysign(kCornerX, dir[0]), std::copysign(kCornerY, dir[1]), 0};
  return {puck[0] - corner[0] - kTouch * dir[0], puck[1] - corner[1] - kTouch * dir[1],
          puck[2] + kPushHeight};
}

// What the expert reads off the state.
struct View {
  Vec3 grip, puck, velocity, goal;  // velocity: the puck's, in the table's plane
  bool low;                         // the fingers are at the puck's height
  int steps_left;                   // env steps until the episode ends
  double step_seconds;
};

Action poke(const Vec3& dir, double strength) {
  return {static_cast<float>(strength * dir[0]), static_cast<float>(strength * dir[1]), 0.0f,
          -1.0f};
}

Action rise(const View& s) {
  return fetch::move(s.grip, {s.grip[0], s.grip[1], s.puck[2] + kHover}, -1.0f);
}

// While the puck glides: push on once after a strong poke's first step, which leaves the puck
// much slower than planned; otherwise rise, then travel above the puck to where the next poke
// would start from where it will rest.
Action while_gliding(const View& s) {
  const Poke now = plan(s.puck, s.goal);
  const Vec3 rel = sub(s.grip, touch_point(s.puck, now.dir));
  if (s.low && std::abs(cross_xy(rel, now.dir)) < 0.01 && std::abs(dot_xy(rel, now.dir)) < kRunUp &&
      dot_xy(s.velocity, now.dir) < now.speed - kPushOnMargin)
    return poke(now.dir, std::clamp((now.speed - kStrongBase) / kStrongGain, 0.0, 1.0));
  if (s.low) return rise(s);
  const Vec3 rest = add(s.puck, glide(s.velocity));
  const Poke next = plan(rest, s.goal);
  const Vec3 back = sub(touch_point(rest, next.dir), scale(next.dir, next.run_up() + kStandOff));
  return fetch::move(s.grip, {back[0], back[1], s.puck[2] + kHover}, -1.0f);
}

// The puck at rest: go behind it on the poke's line (low where the way is clear, else above),
// close in, and poke when the glide would end just before the episode does.
Action at_rest(const View& s) {
  using fetch::move;
  const Poke next = plan(s.puck, s.goal);
  const Vec3 touch = touch_point(s.puck, next.dir);
  const Vec3 start = sub(touch, scale(next.dir, next.run_up()));
  const Vec3 back = sub(start, scale(next.dir, kStandOff));
  const Vec3 rel = sub(s.grip, touch);
  const bool on_line = s.low && std::abs(cross_xy(rel, next.dir)) < 0.004 &&
                       dot_xy(rel, next.dir) > -(kStandOff + next.run_up() + 0.008);
  if (on_line) {
    if (dot_xy(sub(s.grip, start), next.dir) < -kCloseEnough) return move(s.grip, start, -1.0f);
    if (s.steps_left > steps_to_rest(next.speed, next.dir, s.step_seconds) + kSpareSteps)
      return move(s.grip, start, -1.0f);
    return poke(next.dir, next.strong ? 1.0 : std::clamp(next.speed / kPokeSpeed, kMinPoke, 1.0));
  }
  if (xy_distance(s.grip, back) <= 0.01) return move(s.grip, back, -1.0f);  // descend
  if (clear_of(s.puck, s.grip, back)) return move(s.grip, back, -1.0f);
  if (s.low) return rise(s);
  return move(s.grip, {back[0], back[1], s.puck[2] + kHover}, -1.0f);
}

class Slide final : public fetch::FetchTask {
 public:
  Slide()
      : FetchTask({.name = "FetchSlide-v4",
                   .family = fetch::kFamily,
                   .instruction = "Hit the puck so it slides and rests at the desired goal.",
                   .scene = "fetch/slide.xml",
                   .upstream_scene = "slide.xml",
                   .hand_init_pos = {-0.498, 0.005, -0.431 - 0.02},
                   .initial_qpos = fetch::initial_qpos(0.05, Vec3{1.7, 1.1, 0.41})},
                  {.object_range = 0.1, .target_range = 0.3, .target_offset = {0.4, 0, 0}}) {}

  // Pokes the puck with a corner of the closed fingers so that it comes to rest at the goal as
  // the episode ends; a puck that stops short is poked again if there is time.
  Action expert(const Scene& scene, const Configuration& config) const override {
    View s;
    s.grip = scene.embodiment->tcp(*scene.physics);
    s.puck = object_pos(scene);
    s.velocity = flat(object_velocity(scene));
    s.goal = config.goal;
    s.low = s.grip[2] < s.puck[2] + 0.025;
    s.steps_left = fetch::kHorizon - fetch::elapsed_steps(scene);
    s.step_seconds = fetch::kSubsteps * scene.model->opt.timestep;
    if (norm(s.velocity) > kMoving) return while_gliding(s);
    if (xy_distance(s.goal, s.puck) < fetch::kSuccessDistance / 2) return rise(s);
    return at_rest(s);
  }
};

}  // namespace

std::unique_ptr<Task> make_fetch_slide() { return std::make_unique<Slide>(); }

}  // namespace lagea::tasks

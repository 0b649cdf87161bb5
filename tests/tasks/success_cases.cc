#include "success_cases.h"

#include "tasks/metaworld/common.h"

namespace lagea::tasks::testing {

void set_qpos(Scene& scene, const char* name, std::initializer_list<double> values) {
  const int joint = scene.physics->joint_id(name);
  double* qpos = &scene.physics->joint_qpos(joint);
  for (double v : values) *qpos++ = v;
}

namespace {

// Puts the tool centre point at `target` by moving the hand's free joint.
void put_tcp(Scene& scene, const Vec3& target) {
  scene.physics->forward();
  const Vec3 offset =
      mw::sub(scene.embodiment->tcp(*scene.physics), scene.embodiment->hand(*scene.physics));
  const Vec3 hand = mw::sub(target, offset);
  set_qpos(scene, "hand_free", {hand[0], hand[1], hand[2]});
}

// The puck at the goal, displaced along x by `d`.
void put_puck(Scene& scene, const Configuration& config, double d) {
  set_qpos(scene, "objjoint", {config.goal[0] + d, config.goal[1], config.goal[2]});
}

// Swings the door (bisection on `doorjoint`) until the handle's x is `d` right of the goal's;
// the handle's x falls monotonically as the door opens over its range -2..0.
void swing_door(Scene& scene, const Configuration& config, double d) {
  const int handle = scene.physics->geom_id("handle");
  double closed = 0.0, open = -2.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = (closed + open) / 2;
    set_qpos(scene, "doorjoint", {mid});
    scene.physics->forward();
    (scene.physics->data()->geom_xpos[3 * handle] > config.goal[0] + d ? closed : open) = mid;
  }
}

// Fetch: moves the whole robot on its base slides so that the grip is at `target`.
void put_grip(Scene& scene, const Vec3& target) {
  scene.physics->forward();
  const Vec3 delta = mw::sub(target, scene.embodiment->tcp(*scene.physics));
  const char* slides[] = {"robot0:slide0", "robot0:slide1", "robot0:slide2"};
  for (int i = 0; i < 3; ++i) {
    scene.physics->joint_qpos(scene.physics->joint_id(slides[i])) += delta[i];
  }
}

// Fetch: the object at the goal, displaced along x by `d` (success below 0.05).
void put_object(Scene& scene, const Configuration& config, double d) {
  set_qpos(scene, "object0:joint", {config.goal[0] + d, config.goal[1], config.goal[2]});
}

}  // namespace

const std::vector<SuccessCase>& success_cases() {
  static const std::vector<SuccessCase> cases = {
      {"reach-v2",  // threshold 0.05
       [](Scene& s, const Configuration& c, bool ok) {
         put_tcp(s, mw::add(c.goal, {0, 0, ok ? 0.04 : 0.06}));
       }},
      {"push-v2",  // threshold 0.05
       [](Scene& s, const Configuration& c, bool ok) { put_puck(s, c, ok ? 0.04 : 0.06); }},
      {"pick-place-v2",  // threshold 0.07
       [](Scene& s, const Configuration& c, bool ok) { put_puck(s, c, ok ? 0.06 : 0.08); }},
      {"button-press-topdown-v2",  // button top within 0.024 of the goal height
       [](Scene& s, const Configuration&, bool ok) {
         // At rest the top is 0.0935 above the goal.
         set_qpos(s, "btnbox_joint", {ok ? -0.075 : -0.065});
       }},
      {"peg-insert-side-v2",  // |(head - goal) * (1, 2, 2)| <= 0.07; the head is 0.1 in -x
       [](Scene& s, const Configuration& c, bool ok) {
         const double dy = ok ? 0.03 : 0.04;  // weighted: 0.06 and 0.08
         set_qpos(s, "pegjoint", {c.goal[0] + 0.1, c.goal[1] + dy, c.goal[2]});
       }},
      {"door-open-v2",  // |handle x - goal x| <= 0.08
       [](Scene& s, const Configuration& c, bool ok) { swing_door(s, c, ok ? 0.07 : 0.09); }},
      {"drawer-open-v2",  // |handle - goal| <= 0.03; closed, the handle is 0.19 short of the goal
       [](Scene& s, const Configuration&, bool ok) {
         set_qpos(s, "goal_slidey", {ok ? -0.17 : -0.15});
       }},
      {"drawer-close-v2",  // |handle - goal| <= 0.065; the error is (0, slide - 0.01, 0.05)
       [](Scene& s, const Configuration&, bool ok) {
         set_qpos(s, "goal_slidey", {ok ? -0.02 : -0.04});  // errors 0.058 and 0.071
       }},
      {"window-open-v2",  // |handle x - goal x| <= 0.05; closed, the handle is 0.24 short
       [](Scene& s, const Configuration&, bool ok) {
         set_qpos(s, "window_slide", {ok ? 0.2 : 0.18});
       }},
      {"window-close-v2",  // |handle x - goal x| <= 0.05; closed, the handle is 0.01 past it
       [](Scene& s, const Configuration&, bool ok) {
         set_qpos(s, "window_slide", {ok ? 0.03 : 0.05});
       }},
      {"FetchReach-v4",  // |grip - goal| < 0.05
       [](Scene& s, const Configuration& c, bool ok) {
         put_grip(s, mw::add(c.goal, {0, 0, ok ? 0.04 : 0.06}));
       }},
      {"FetchPush-v4",
       [](Scene& s, const Configuration& c, bool ok) { put_object(s, c, ok ? 0.04 : 0.06); }},
      {"FetchSlide-v4",
       [](Scene& s, const Configuration& c, bool ok) { put_object(s, c, ok ? 0.04 : 0.06); }},
      {"FetchPickAndPlace-v4",
       [](Scene& s, const Configuration& c, bool ok) { put_object(s, c, ok ? 0.04 : 0.06); }},
  };
  return cases;
}

}  // namespace lagea::tasks::testing

#include "feedback/builtin_critic.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/rng.h"
#include "feedback/taxonomy.h"

namespace lagea::feedback {
namespace {

double dist(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

double cm(double metres) { return 100.0 * metres; }

// Per-episode measurements the rules read; steps are -1 when the event never happened.
struct Track {
  int length = 0;
  std::vector<double> hand_object;  // (T) tcp to object
  std::vector<double> to_goal;      // (T) object (hand for reach) to goal
  int closest_object = 0;           // argmin hand_object
  int first_near = -1;              // first step with the hand at the object
  int first_close_near = -1;        // first step the gripper closed at the object
  int first_grasp = -1, last_grasp = -1;
  int first_moved = -1;  // first step the object left its start
  int first_success = -1;
  int best_goal = 0;       // argmin to_goal
  int stray_contact = -1;  // first new contact while far from the object
};

int argmin(const std::vector<double>& v) {
  return static_cast<int>(std::min_element(v.begin(), v.end()) - v.begin());
}

Track measure(const EpisodeRecord& r, const CriticConfig& c) {
  Track t;
  t.length = r.length();
  const StepState& start = r.steps.front();
  for (int i = 0; i < t.length; ++i) {
    const StepState& s = r.steps[i];
    double d_obj = dist(s.tcp, s.object);
    t.hand_object.push_back(d_obj);
    t.to_goal.push_back(dist(r.goal_for_hand ? s.tcp : s.object, s.goal));
    bool near = d_obj < c.near_m;
    if (near && t.first_near < 0) t.first_near = i;
    if (near && s.finger_opening < c.closed_opening && t.first_close_near < 0) {
      t.first_close_near = i;
    }
    if (s.object_grasped) {
      if (t.first_grasp < 0) t.first_grasp = i;
      t.last_grasp = i;
    }
    if (t.first_moved < 0 && dist(s.object, start.object) > c.moved_m) t.first_moved = i;
    if (s.success && t.first_success < 0) t.first_success = i;
    if (t.stray_contact < 0 && s.num_contacts > start.num_contacts && d_obj > 2 * c.near_m) {
      t.stray_contact = i;
    }
  }
  t.closest_object = argmin(t.hand_object);
  t.best_goal = argmin(t.to_goal);
  return t;
}

struct Diagnosis {
  std::string code;
  std::string reason;  // lower-case clause: "the gripper never closed ..."
  std::vector<std::string> secondary;
  std::vector<int> key_frames;
  double confidence = 0.8;
};

// Angle in degrees between the tcp's motion into step `at` and straight down.
double approach_angle_deg(const EpisodeRecord& r, int at, int window) {
  const Vec3& a = r.steps[std::max(0, at - window)].tcp;
  const Vec3& b = r.steps[at].tcp;
  Vec3 v{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double n = std::hypot(v[0], v[1], v[2]);
  if (n < 1e-4) return 0;  // no motion: nothing says the approach was wrong
  return std::acos(std::clamp(-v[2] / n, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// Moved but not at the goal: on course and short of it (insufficient force) or off course (drift).
Diagnosis moved_not_at_goal(const EpisodeRecord& r, const Track& t, const CriticConfig& c) {
  const StepState& first = r.steps.front();
  const StepState& last = r.steps.back();
  const Vec3& p0 = r.goal_for_hand ? first.tcp : first.object;
  const Vec3& p1 = r.goal_for_hand ? last.tcp : last.object;
  const Vec3& g = last.goal;
  Vec3 u{p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  double len2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  double s = ((g[0] - p0[0]) * u[0] + (g[1] - p0[1]) * u[1] + (g[2] - p0[2]) * u[2]) / len2;
  Vec3 foot{p0[0] + s * u[0], p0[1] + s * u[1], p0[2] + s * u[2]};
  double lateral = dist(g, foot);
  int end = t.length - 1;
  if (!r.goal_for_hand && s > 1 && lateral < c.on_course_m) {
    return {codes::kInsufficientForce,
            fmt::format("the object moved towards the goal but stopped {:.1f} cm short of it",
                        cm(t.to_goal[end])),
            {},
            {t.first_moved, end}};
  }
  std::string what = r.goal_for_hand ? "hand" : "object";
  return {
      codes::kDriftFromGoal,
      fmt::format("the {} came within {:.1f} cm of the goal at step {} but ended {:.1f} cm "
                  "away, off its course by {:.1f} cm",
                  what, cm(t.to_goal[t.best_goal]), t.best_goal, cm(t.to_goal[end]), cm(lateral)),
      {},
      {t.best_goal, end}};
}

Diagnosis never_reached(const Track& t) {
  if (t.stray_contact >= 0) {
    return {codes::kWrongObject,
            fmt::format("the gripper touched something else at step {} while {:.1f} cm from the "
                        "task's object",
                        t.stray_contact, cm(t.hand_object[t.stray_contact])),
            {},
            {t.stray_contact, t.closest_object}};
  }
  return {codes::kDriftFromGoal,
          fmt::format("the hand never reached the object, coming no closer than {:.1f} cm at "
                      "step {}",
                      cm(t.hand_object[t.closest_object]), t.closest_object),
          {},
          {t.closest_object, t.length - 1},
          0.6};
}

Diagnosis grasp_failure(const EpisodeRecord& r, const Track& t, const CriticConfig& c) {
  if (t.first_close_near < 0) {
    return {codes::kFailedGrasp,
            fmt::format("the gripper reached the object at step {} but never closed on it",
                        t.first_near),
            {},
            {t.first_near, t.closest_object}};
  }
  double angle = approach_angle_deg(r, t.first_close_near, c.approach_window);
  if (angle > c.side_approach_deg) {
    return {codes::kBadApproach,
            fmt::format("the gripper came at the object {:.0f} degrees off vertical and closed "
                        "beside it at step {}",
                        angle, t.first_close_near),
            {codes::kFailedGrasp},
            {std::max(0, t.first_close_near - c.approach_window), t.first_close_near}};
  }
  return {
      codes::kFailedGrasp,
      fmt::format("the gripper closed at step {} without holding the object", t.first_close_near),
      {},
      {t.first_close_near, t.closest_object}};
}

Diagnosis diagnose_failure(const EpisodeRecord& r, const Track& t, const CriticConfig& c) {
  int end = t.length - 1;
  if (!r.goal_for_hand) {
    if (t.first_near < 0) return never_reached(t);
    if (r.needs_grasp && t.first_grasp < 0) return grasp_failure(r, t, c);
    if (r.needs_grasp && t.last_grasp < end) {
      return {codes::kFailedGrasp,
              fmt::format("the object slipped out of the gripper at step {}, {:.1f} cm from the "
                          "goal",
                          t.last_grasp + 1, cm(t.to_goal[t.last_grasp])),
              {codes::kDriftFromGoal},
              {t.first_grasp, t.last_grasp + 1}};
    }
    if (t.first_moved < 0) {
      return {
          codes::kInsufficientForce,
          fmt::format("the gripper reached the object at step {} but never moved it", t.first_near),
          {},
          {t.first_near, end}};
    }
  }
  return moved_not_at_goal(r, t, c);
}

Diagnosis diagnose_success(const EpisodeRecord& r, const Track& t) {
  int done = t.first_success >= 0 ? t.first_success : t.length - 1;
  std::string reason;
  if (r.goal_for_hand) {
    reason = fmt::format("the hand reached the goal at step {}", done);
  } else if (t.first_grasp >= 0) {
    reason = fmt::format(
        "the gripper grasped the object at step {} and brought it to the goal "
        "by step {}",
        t.first_grasp, done);
  } else {
    reason = fmt::format("the robot moved the object to the goal by step {}", done);
  }
  std::vector<int> frames = {done};
  if (t.first_grasp >= 0) frames.insert(frames.begin(), t.first_grasp);
  return {codes::kGoodGrasp, reason, {}, frames, 0.9};
}

// A plausible but wrong failure: what an unreliable VLM says instead.
Diagnosis wrong_failure(const Diagnosis& truth, Rng& rng) {
  std::vector<std::string> others;
  for (const auto& name : code_names(false)) {
    if (name != truth.code && name != codes::kUnknown) others.push_back(name);
  }
  Diagnosis d = truth;
  d.code = others[rng.integer(0, static_cast<int64_t>(others.size()) - 1)];
  d.secondary.clear();
  static const std::vector<std::pair<std::string, std::string>> kReasons = {
      {codes::kWrongObject, "the gripper interacted with something other than the task's object"},
      {codes::kBadApproach, "the gripper approached the object from the side instead of above"},
      {codes::kFailedGrasp, "the gripper did not establish a stable grasp on the object"},
      {codes::kInsufficientForce, "the robot touched the object but did not move it far enough"},
      {codes::kDriftFromGoal, "the trajectory drifted away from the goal without correction"},
  };
  for (const auto& [code, reason] : kReasons) {
    if (code == d.code) d.reason = reason;
  }
  return d;
}

std::string fix_for(const std::string& code) {
  if (code == codes::kWrongObject)
    return "Move to the task's object first and interact only with it.";
  if (code == codes::kBadApproach) {
    return "Approach the object from directly above, then descend and close the gripper.";
  }
  if (code == codes::kFailedGrasp) {
    return "Centre the gripper on the object, close it fully and keep it closed while moving.";
  }
  if (code == codes::kInsufficientForce) {
    return "Keep contact and push or pull the object further along the required direction.";
  }
  if (code == codes::kDriftFromGoal) {
    return "Head straight for the goal and correct the course as soon as it deviates.";
  }
  return kNoFix;
}

// 1-3 distinct steps inside the episode, ascending.
std::vector<int> clean_frames(std::vector<int> frames, int length) {
  for (int& f : frames) f = std::clamp(f, 0, length - 1);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  if (frames.size() > 3) frames.resize(3);
  return frames;
}

std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string goal_phrase(const EpisodeRecord& r) {
  std::string s = r.instruction.empty() ? r.task : r.instruction;
  while (!s.empty() && (s.back() == '.' || s.back() == ' ')) s.pop_back();
  if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

}  // namespace

Reflection critique(const EpisodeRecord& record, const CriticConfig& config, uint64_t seed,
                    uint64_t episode) {
  LAGEA_CHECK(record.length() > 0);
  Track track = measure(record, config);
  Diagnosis d =
      record.success ? diagnose_success(record, track) : diagnose_failure(record, track, config);
  // both draws always happen, so the stream does not depend on the outcome
  Rng rng = Rng::derive(seed, episode);
  bool wrong_code = rng.bernoulli(config.noise);
  bool wrong_frames = rng.bernoulli(config.noise);
  if (wrong_code && !record.success) d = wrong_failure(d, rng);
  if (wrong_frames) {
    for (int& f : d.key_frames) f = static_cast<int>(rng.integer(0, record.length() - 1));
  }

  Reflection r;
  r.task = record.task;
  r.outcome = record.outcome();
  r.primary_error = {d.code, capitalised(d.reason) + "."};
  r.secondary_factors = d.secondary;
  r.key_frame_indices = clean_frames(d.key_frames, record.length());
  r.suggested_fix = record.success ? kNoFix : fix_for(d.code);
  r.confidence = d.confidence;
  r.summary = fmt::format("The robot {} to {} because {}.", record.success ? "managed" : "failed",
                          goal_phrase(record), d.reason);
  return r;
}

}  // namespace lagea::feedback

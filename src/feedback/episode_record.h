// What feedback knows about an episode: the task, the outcome, privileged simulator state per
// step (for the built-in critic) and the sampled frames (for a VLM). The training loop fills it
// from the environment's StepInfo; feedback never reaches into the environment itself.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "render/image.h"

namespace lagea::feedback {

using Vec3 = std::array<double, 3>;

// Privileged state after one env step (metres, world frame).
struct StepState {
  Vec3 hand{};                  // hand body
  Vec3 tcp{};                   // finger-pad midpoint
  Vec3 object{};                // the task's object
  Vec3 goal{};                  // the goal position
  double finger_opening = 0;    // observation slot 3: 1 open, ~0 closed
  int num_contacts = 0;         // all contacts in the scene
  bool object_grasped = false;  // both finger pads touch the object
  bool success = false;         // the task's success test on this step
};

struct Frame {
  int step = 0;  // the episode step it shows
  render::Image image;
};

struct EpisodeRecord {
  std::string task;              // upstream id, e.g. "pick-place-v2"
  std::string instruction;       // the task's language instruction
  std::string family;            // the task's family ("metaworld", "fetch"): the prompt's examples
  bool needs_grasp = false;      // the task has a body to grasp (pick-place, push, peg...)
  bool goal_for_hand = false;    // the goal is where the hand must go (reach), not the object
  bool success = false;          // the outcome observed in the env (success at any step)
  std::vector<StepState> steps;  // (T), one per env step
  std::vector<Frame> frames;     // (N) sampled frames for a VLM, ascending steps

  int length() const { return static_cast<int>(steps.size()); }
  std::string outcome() const { return success ? "success" : "failure"; }
};

// Steps of `count` frames spread uniformly over an episode of `length` steps, endpoints included
// (round(linspace(0, length-1, count)), deduplicated); all steps when count >= length.
std::vector<int> frame_steps(int length, int count);

}  // namespace lagea::feedback

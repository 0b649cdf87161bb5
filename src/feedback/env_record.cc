#include "feedback/env_record.h"

#include <algorithm>

namespace lagea::feedback {

StepState step_state(const env::StepInfo& info) {
  return {info.hand,           info.tcp,          info.object,         info.goal,
          info.finger_opening, info.num_contacts, info.object_grasped, info.success};
}

EpisodeRecorder::EpisodeRecorder(const tasks::TaskInfo& task, int horizon, int num_frames)
    : frame_steps_(frame_steps(horizon, num_frames)) {
  record_.task = task.name;
  record_.instruction = task.instruction;
  record_.family = task.family;
  record_.goal_for_hand = task.goal_is_for_hand;
  record_.needs_grasp = task.needs_grasp;
  record_.steps.reserve(horizon);
}

bool EpisodeRecorder::wants_frame(int step) const {
  return std::binary_search(frame_steps_.begin(), frame_steps_.end(), step);
}

void EpisodeRecorder::add(const env::StepInfo& info, const render::Image* frame) {
  int step = record_.length();
  record_.steps.push_back(step_state(info));
  record_.success = record_.success || info.success;
  if (frame != nullptr && wants_frame(step)) record_.frames.push_back({step, *frame});
}

}  // namespace lagea::feedback

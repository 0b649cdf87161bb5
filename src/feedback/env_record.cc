#include "feedback/env_record.h"

#include <algorithm>

#include "tasks/registry.h"

namespace lagea::feedback {

StepState step_state(const env::StepInfo& info) {
  return {info.hand,         info.tcp,           info.object,         info.goal,
          info.finger_opening, info.num_contacts, info.object_grasped, info.success};
}

EpisodeRecorder::EpisodeRecorder(const env::Environment& environment, int num_frames)
    : frame_steps_(frame_steps(environment.horizon(), num_frames)) {
  const auto& task = environment.task();
  record_.task = task.name;
  record_.instruction = task.instruction;
  // the task's grasp body is only known once bound to a scene: bind a fresh instance
  auto probe = tasks::make_task(task.name);
  probe->bind(environment.physics());
  // reach scenes carry a puck, but the goal is for the hand and nothing needs grasping
  record_.goal_for_hand = task.name.starts_with("reach");
  record_.needs_grasp = !record_.goal_for_hand && probe->grasp_body() >= 0;
  record_.steps.reserve(environment.horizon());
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

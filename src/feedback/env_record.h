// Filling an EpisodeRecord from the environment: the one place feedback meets env. The training
// loop and `lagea reflect` create a recorder at reset and add each step's StepInfo (and, at the
// sampled steps, the frame). A recorder needs only the task's info, so a loop that holds an
// abstract environment can record too.
#pragma once

#include "env/environment.h"
#include "feedback/episode_record.h"

namespace lagea::feedback {

StepState step_state(const env::StepInfo& info);

class EpisodeRecorder {
 public:
  // A record for `task` in episodes of `horizon` steps; frames are kept at
  // frame_steps(horizon, num_frames).
  EpisodeRecorder(const tasks::TaskInfo& task, int horizon, int num_frames);
  // The same for the environment's task and horizon.
  EpisodeRecorder(const env::Environment& environment, int num_frames)
      : EpisodeRecorder(environment.task(), environment.horizon(), num_frames) {}

  // Whether the frame of env step `step` (0-based, the state after the action) is wanted.
  bool wants_frame(int step) const;
  // Adds the state after the next step; `frame` only where wants_frame() said so.
  void add(const env::StepInfo& info, const render::Image* frame = nullptr);
  const EpisodeRecord& record() const { return record_; }
  EpisodeRecord take() { return std::move(record_); }

 private:
  EpisodeRecord record_;
  std::vector<int> frame_steps_;
};

}  // namespace lagea::feedback

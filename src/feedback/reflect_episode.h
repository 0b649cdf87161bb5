// One episode, one reflection: runs the scripted expert or a random policy on a task, records it
// and asks the configured backend. What `lagea reflect` does to check a VLM server before a run.
#pragma once

#include <string>

#include "env/environment.h"
#include "feedback/async_feedback.h"
#include "feedback/backend.h"
#include "feedback/config.h"

namespace lagea::feedback {

struct ReflectOptions {
  env::EnvConfig env;             // task, variant, seed
  std::string policy = "expert";  // expert | random
  std::string camera;             // "": the family's default (Meta-World: corner2, LaGEA's)
  int frame_size = 256;           // frames sent to a VLM (reference resolution)
  FeedbackConfig feedback;
  Backend::AttemptLog on_attempt;  // a line per model call (none: quiet)
};

// Frames are rendered only for a VLM backend (the built-in critic reads state). Throws
// lagea::Error for a bad task, policy or config; a failed reflection is returned, not thrown.
Delivery reflect_episode(const ReflectOptions& options);

}  // namespace lagea::feedback

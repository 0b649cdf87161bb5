#include "feedback/reflect_episode.h"

#include <fmt/ranges.h>

#include <algorithm>

#include "core/error.h"
#include "core/nearest.h"
#include "core/rng.h"
#include "feedback/env_record.h"

namespace lagea::feedback {

Delivery reflect_episode(const ReflectOptions& o) {
  if (o.policy != "expert" && o.policy != "random") {
    fail("policy '{}' is not expert|random", o.policy);
  }
  auto seed = static_cast<uint64_t>(o.env.seed);
  auto backend = make_backend(o.feedback, seed);  // fails early on a bad spec, before the episode
  backend->set_attempt_log(o.on_attempt);
  env::Environment environment(o.env);
  // the built-in critic never renders, so check the camera anyway: a typo is refused, not unused
  const auto& cameras = environment.family().cameras;
  if (!o.camera.empty() && std::find(cameras.begin(), cameras.end(), o.camera) == cameras.end()) {
    fail("camera '{}' is not one of the {} family's{}: {}", o.camera, environment.family().name,
         did_you_mean(o.camera, cameras), fmt::join(cameras, ", "));
  }
  environment.reset(seed);
  bool frames = backend_sees_frames(o.feedback.vlm);
  EpisodeRecorder recorder(environment, o.feedback.num_frames);
  Rng policy_rng = Rng::derive(seed, 1);
  std::vector<float> action(environment.action_dim());
  for (int t = 0; t < environment.horizon(); ++t) {
    if (o.policy == "expert") {
      action = environment.expert_action();
    } else {
      for (float& a : action) a = static_cast<float>(policy_rng.uniform(-1, 1));
    }
    env::Step step = environment.step(action);
    if (frames && recorder.wants_frame(t)) {
      render::Image image = environment.render(o.camera, o.frame_size, o.frame_size);
      recorder.add(step.info, &image);
    } else {
      recorder.add(step.info);
    }
    if (step.truncated) break;  // a diverged simulation ends the episode early
  }
  EpisodeRecord record = recorder.take();
  Delivery d{0, record.task, record.instruction, {}};
  d.result = backend->reflect(record, History(o.feedback.history).digest(record.task), 0);
  return d;
}

}  // namespace lagea::feedback

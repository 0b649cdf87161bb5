// Where a training step's wall time goes (issue #14's breakdown): the trainer marks the end of
// each stage of a step on one clock, so the stages add up to the main thread's wall time; the
// side threads' busy time (head training, relay's plain agent) overlaps it and is reported
// beside it. metrics.csv gets each episode's ms per env step (columns "time_<stage>_ms"),
// summary.json the session's.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace lagea::experiments {

enum class Stage {
  kAct,         // the policy's action (or the warm-up's random one)
  kPhysics,     // the environment step; one lap per env step, so it also counts the steps
  kRender,      // the training camera's frame
  kEncode,      // its image embedding
  kRecord,      // the feedback channel's record of the step
  kStore,       // the replay row
  kSample,      // the update's batch (and starting relay's plain agent on it)
  kReward,      // the method's reward forward pass (and the start of its head training)
  kSac,         // SAC's update(s) (with relay, waiting for the plain agent's too)
  kWaitHeads,   // waiting for the last update's head training, where it settles: the next
                // update, an episode's end, an evaluation, a checkpoint
  kEpisodeEnd,  // key frames, reflection hand-off, logs
  kEval,
  kCheckpoint,
  kCount
};

enum class SideJob { kHeads, kPlainSac, kCount };

class StageClock {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr size_t kStages = static_cast<size_t>(Stage::kCount);
  static constexpr size_t kSideJobs = static_cast<size_t>(SideJob::kCount);

  // metrics.csv's columns: the stages', then the side jobs' ("time_heads_ms", ...).
  static const std::vector<std::string>& columns();

  // Laps are measured from now on: what was lapped before (the set-up's first episode reset)
  // and the time since are no stage's.
  Clock::time_point start();
  // The time since the previous lap (or start) went to `stage`; returns the lap's time.
  Clock::time_point lap(Stage stage);
  // A side thread's busy seconds so far (cumulative, as SideThread counts them).
  void side_total(SideJob job, double seconds);

  // The episode's ms per env step, in columns() order (NaN when it took no step in this
  // session); the next episode's sums start from zero.
  std::vector<double> end_episode();
  // The session's ms per env step of each stage and side job, named as in columns() without
  // "time_" and "_ms".
  std::vector<std::pair<std::string, double>> session() const;

 private:
  struct Sums {
    std::array<double, kStages + kSideJobs> seconds{};
    int64_t steps = 0;
  };
  static std::vector<double> ms_per_step(const Sums& sums);

  Clock::time_point last_ = Clock::now();
  std::array<double, kSideJobs> side_seen_{};  // side totals at the last side_total()
  Sums episode_, session_;
};

}  // namespace lagea::experiments

// Progress on the terminal. On a TTY: one line rewritten in place (step/total, steps/s, ETA,
// last eval success, recent episode success rate, reflection counts). Otherwise quiet except one
// line per eval.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <functional>
#include <string>

#include "experiments/evaluate.h"

namespace lagea::experiments {

class Progress {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  // `warmup`: the warm-up's last step; the rate starts over there, so the evaluation line
  // printed at that step shows no ETA rather than the warm-up's. `clock` is the time source
  // (tests pass their own).
  Progress(std::FILE* out, int64_t total, int64_t warmup = 0,
           Clock clock = std::chrono::steady_clock::now);

  void update(int64_t step);
  // Steps per second over the last minute, counted from the first update on (none until a
  // second of updates has passed): a fast warm-up does not make the update phase's ETA.
  double steps_per_s() const;
  // Seconds to the last step at that rate; negative when there is no rate yet.
  double eta_s() const;
  void episode(bool success);
  void eval(int64_t step, const EvalResult& result);
  // Reflection counts so far (methods with feedback), shown so a misbehaving server is seen at
  // once.
  void feedback(int64_t delivered, int64_t repaired, int64_t failed, int64_t late);
  // Ends the updating line.
  void finish();

 private:
  struct Sample {
    std::chrono::steady_clock::time_point time;
    int64_t step;
  };
  void draw();

  std::FILE* out_;
  bool tty_;
  int64_t total_, warmup_, step_ = 0;
  double last_eval_ = -1;
  std::string feedback_;     // " | fb ..." once feedback() was called
  std::deque<bool> recent_;  // last episodes' final-step success, for the rate shown
  Clock clock_;
  std::deque<Sample> samples_;  // (time, step) about once a second over the rate's window
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace lagea::experiments

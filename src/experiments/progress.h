// Progress on the terminal. On a TTY: one line rewritten in place (step/total, steps/s, ETA,
// last eval success, recent episode success rate, reflection counts). Otherwise quiet except one
// line per eval.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <string>

#include "experiments/evaluate.h"

namespace lagea::experiments {

class Progress {
 public:
  Progress(std::FILE* out, int64_t total);

  void update(int64_t step);
  void episode(bool success);
  void eval(int64_t step, const EvalResult& result);
  // Reflection counts so far (methods with feedback), shown so a misbehaving server is seen at
  // once.
  void feedback(int64_t delivered, int64_t repaired, int64_t failed, int64_t late);
  // Ends the updating line.
  void finish();

 private:
  double steps_per_s() const;
  void draw();

  std::FILE* out_;
  bool tty_;
  int64_t total_, step_ = 0, first_step_ = -1;
  double last_eval_ = -1;
  std::string feedback_;     // " | fb ..." once feedback() was called
  std::deque<bool> recent_;  // last episodes' final-step success, for the rate shown
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace lagea::experiments

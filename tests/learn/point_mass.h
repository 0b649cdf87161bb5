// A tiny continuous task for learner tests, independent of MuJoCo: a point in the unit square
// moves by 0.1 * action per step towards a random target; dense reward -distance; 20 steps.
// obs = (x, y, target x, target y). A random policy wanders; a good one reaches the target in
// ~5 steps and then stays, so the return separates the two clearly.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "core/rng.h"

namespace lagea::testing {

class PointMass {
 public:
  static constexpr int kObsDim = 4, kActionDim = 2, kHorizon = 20;

  // Every episode is a pure function of its seed.
  std::array<float, kObsDim> reset(uint64_t seed) {
    rng_ = Rng(seed);
    pos_ = {float(rng_.uniform()), float(rng_.uniform())};
    target_ = {float(rng_.uniform()), float(rng_.uniform())};
    t_ = 0;
    return obs();
  }
  // Returns the reward; obs() and done() give the rest.
  float step(std::span<const float> action) {
    for (int i = 0; i < 2; ++i) {
      pos_[i] = std::clamp(pos_[i] + 0.1f * std::clamp(action[i], -1.0f, 1.0f), 0.0f, 1.0f);
    }
    ++t_;
    return -distance();
  }
  std::array<float, kObsDim> obs() const { return {pos_[0], pos_[1], target_[0], target_[1]}; }
  bool done() const { return t_ >= kHorizon; }
  int t() const { return t_; }
  float distance() const { return std::hypot(pos_[0] - target_[0], pos_[1] - target_[1]); }
  bool success() const { return distance() < 0.05f; }

 private:
  Rng rng_;
  std::array<float, 2> pos_{}, target_{};
  int t_ = 0;
};

}  // namespace lagea::testing

// Key frames and per-step weights from an episode's goal-similarity curve s_t (paper "Key Frame
// Generation"). Plain C++: the curve is one float per step.
#pragma once

#include <vector>

#include "core/rng.h"
#include "shaping/config.h"

namespace lagea::shaping {

// Per-episode standardisation (population std); all zeros when std < 1e-8.
std::vector<float> zscore(const std::vector<float>& x);

// p_t = w_s [z(s_t)]_+ + w_v z(|v_t|) + w_a z(|a_t|), v_t = s_t - s_{t-1}, a_t = v_t - v_{t-1},
// v_0 = a_0 = 0.
std::vector<float> saliency(const std::vector<float>& s, const KeyFrameConfig& config);

// Up to max_frames indices: both endpoints, then the highest saliency first (ties: earlier step)
// while every pair stays at least max(1, T / (2 max_frames)) steps apart. Sorted ascending.
std::vector<int> select_key_frames(const std::vector<float>& saliency, int max_frames);

// Ablations: max_frames indices evenly spaced over [0, T-1], or drawn without replacement.
std::vector<int> even_key_frames(int steps, int max_frames);
std::vector<int> random_key_frames(int steps, int max_frames, Rng& rng);

// w_t = floor + (1 - floor) max_k (1 - |t - k| / (h + 1))_+, then scaled to unit mean.
std::vector<float> triangular_weights(int steps, const std::vector<int>& keys, int half_window,
                                      float floor);

struct KeyFrames {
  std::vector<int> indices;       // chosen key frames, ascending (empty in uniform mode)
  std::vector<float> weights;     // (T) unit-mean per-step weights w^_t
  std::vector<float> similarity;  // (T) the goal-similarity curve s_t they came from
};

// The configured mode over one episode. `vlm_indices` (step indices the VLM cited) are used in
// "vlm" mode; out-of-range ones are dropped, and with none left the saliency selector is used.
KeyFrames episode_key_frames(const std::vector<float>& s, const KeyFrameConfig& config, Rng& rng,
                             const std::vector<int>& vlm_indices = {});

}  // namespace lagea::shaping

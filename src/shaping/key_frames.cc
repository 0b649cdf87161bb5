#include "shaping/key_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include "core/error.h"

namespace lagea::shaping {

std::vector<float> zscore(const std::vector<float>& x) {
  std::vector<float> z(x.size(), 0.0f);
  if (x.empty()) return z;
  double mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  double var = 0.0;
  for (float v : x) var += (v - mean) * (v - mean);
  double sd = std::sqrt(var / x.size());
  if (sd < 1e-8) return z;
  for (size_t i = 0; i < x.size(); ++i) z[i] = static_cast<float>((x[i] - mean) / sd);
  return z;
}

std::vector<float> saliency(const std::vector<float>& s, const KeyFrameConfig& config) {
  size_t n = s.size();
  std::vector<float> speed(n, 0.0f), accel(n, 0.0f), v(n, 0.0f);
  for (size_t t = 1; t < n; ++t) {
    v[t] = s[t] - s[t - 1];
    speed[t] = std::abs(v[t]);
    accel[t] = std::abs(v[t] - v[t - 1]);
  }
  // a_1 = v_1 - v_0 with v_0 = 0 is a real acceleration; only a_0 is defined as zero.
  auto zs = zscore(s), zv = zscore(speed), za = zscore(accel);
  std::vector<float> p(n);
  for (size_t t = 0; t < n; ++t) {
    p[t] = config.w_s * std::max(zs[t], 0.0f) + config.w_v * zv[t] + config.w_a * za[t];
  }
  return p;
}

std::vector<int> select_key_frames(const std::vector<float>& saliency, int max_frames) {
  int steps = static_cast<int>(saliency.size());
  if (steps == 0 || max_frames <= 0) return {};
  int spacing = std::max(1, steps / (2 * max_frames));
  std::vector<int> chosen = {0};
  if (steps > 1 && max_frames > 1) chosen.push_back(steps - 1);
  // candidates by descending saliency; stable sort keeps the earlier step first on ties
  std::vector<int> order(steps);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return saliency[a] > saliency[b]; });
  for (int t : order) {
    if (static_cast<int>(chosen.size()) >= max_frames) break;
    bool far = std::all_of(chosen.begin(), chosen.end(),
                           [&](int k) { return std::abs(t - k) >= spacing; });
    if (far) chosen.push_back(t);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

std::vector<int> even_key_frames(int steps, int max_frames) {
  std::vector<int> keys;
  int m = std::min(steps, max_frames);
  for (int i = 0; i < m; ++i) {
    double at = m == 1 ? 0.0 : static_cast<double>(i) * (steps - 1) / (m - 1);
    keys.push_back(static_cast<int>(std::lround(at)));
  }
  return keys;
}

std::vector<int> random_key_frames(int steps, int max_frames, Rng& rng) {
  std::vector<int> all(steps);
  std::iota(all.begin(), all.end(), 0);
  int m = std::min(steps, max_frames);
  // partial Fisher-Yates: the first m slots become a uniform sample without replacement
  for (int i = 0; i < m; ++i) std::swap(all[i], all[rng.integer(i, steps - 1)]);
  std::vector<int> keys(all.begin(), all.begin() + m);
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::vector<float> triangular_weights(int steps, const std::vector<int>& keys, int half_window,
                                      float floor) {
  std::vector<float> w(steps, 0.0f);
  for (int t = 0; t < steps; ++t) {
    float tri = 0.0f;
    for (int k : keys) {
      tri = std::max(tri, 1.0f - std::abs(t - k) / static_cast<float>(half_window + 1));
    }
    w[t] = floor + (1.0f - floor) * tri;
  }
  double mean = steps ? std::accumulate(w.begin(), w.end(), 0.0) / steps : 1.0;
  if (mean > 0) {
    for (float& x : w) x = static_cast<float>(x / mean);
  }
  return w;
}

namespace {

std::vector<int> valid_indices(const std::vector<int>& indices, int steps) {
  std::vector<int> out;
  for (int k : indices) {
    if (k >= 0 && k < steps) out.push_back(k);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

KeyFrames episode_key_frames(const std::vector<float>& s, const KeyFrameConfig& config, Rng& rng,
                             const std::vector<int>& vlm_indices) {
  int steps = static_cast<int>(s.size());
  const std::string& mode = config.mode;
  if (mode == "uniform") return {{}, std::vector<float>(steps, 1.0f), s};
  std::vector<int> keys;
  if (mode == "random")
    keys = random_key_frames(steps, config.max_frames, rng);
  else if (mode == "even")
    keys = even_key_frames(steps, config.max_frames);
  else if (mode == "vlm")
    keys = valid_indices(vlm_indices, steps);
  else if (mode != "saliency")
    fail("key_frames.mode '{}' is not a known mode", mode);
  if (keys.empty()) keys = select_key_frames(saliency(s, config), config.max_frames);
  return {keys, triangular_weights(steps, keys, config.half_window, config.floor), s};
}

}  // namespace lagea::shaping

#include "feedback/episode_record.h"

#include <cmath>

#include "core/error.h"

namespace lagea::feedback {

std::vector<int> frame_steps(int length, int count) {
  LAGEA_CHECK(length >= 0 && count >= 1);
  std::vector<int> steps;
  if (length == 0) return steps;
  if (count == 1 || length == 1) return {length - 1};
  for (int i = 0; i < count; ++i) {
    int s = static_cast<int>(std::lround(static_cast<double>(i) * (length - 1) / (count - 1)));
    if (steps.empty() || s != steps.back()) steps.push_back(s);
  }
  return steps;
}

}  // namespace lagea::feedback

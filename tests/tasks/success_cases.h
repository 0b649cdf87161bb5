// Hand-placed success cases, one per registered task (success_test.cc insists on it): a state
// that satisfies the task's success threshold and one just outside it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tasks/task.h"

namespace lagea::tasks::testing {

struct SuccessCase {
  std::string task;  // upstream name, e.g. "reach-v2"
  // Puts the scene (our scene, configuration already placed) into a state that satisfies
  // (`satisfy`) or violates the success test. The caller runs mj_forward afterwards.
  std::function<void(Scene& scene, const Configuration& config, bool satisfy)> pose;
};

const std::vector<SuccessCase>& success_cases();

// Sets the qpos of joint `name` from `values` (1 for hinge/slide, 3 = position of a free joint).
void set_qpos(Scene& scene, const char* name, std::initializer_list<double> values);

}  // namespace lagea::tasks::testing

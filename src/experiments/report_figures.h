// The report's figures, drawn by gnuplot (gnuplot.h) as PNG: aggregate scores with their CIs,
// probabilities of improvement, performance profiles and learning curves per task.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/report_aggregates.h"

namespace lagea::experiments {

// IQM and mean per method, one panel each, both protocols, with 95 % CI bars.
void draw_aggregates(const std::vector<MethodAggregate>& final_step,
                     const std::vector<MethodAggregate>& any_step,
                     const std::filesystem::path& png);
// P(x > y) with CI bars for each pair of methods (x before y in the method order).
void draw_improvements(const std::vector<Improvement>& improvements,
                       const std::vector<std::string>& methods, const std::filesystem::path& png);
// Fraction of runs above each threshold, a curve and CI band per method.
void draw_profiles(const std::vector<Profile>& profiles, const std::filesystem::path& png);
// One panel per task: each method's mean success over seeds with its CI band; `protocol` names
// the success in the title ("final-step", "any-step").
void draw_learning_curves(const std::vector<std::string>& tasks,
                          const std::vector<std::string>& methods,
                          const std::vector<LearningCurve>& curves, const std::string& protocol,
                          const std::filesystem::path& png);

}  // namespace lagea::experiments

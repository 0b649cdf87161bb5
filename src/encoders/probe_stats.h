// Rank statistics for judging an encoder: does frame-goal similarity rise along an expert
// episode (Spearman), and does it separate success frames from failure frames (ROC-AUC)?
#pragma once

#include <span>
#include <vector>

namespace lagea::encoders {

// Ranks 1..n, ties sharing their average rank.
std::vector<double> average_ranks(std::span<const double> values);

// Spearman's rho (Pearson correlation of average ranks), in [-1, 1]; 0 when either input is
// constant (no ordering to correlate). Throws lagea::Error for different lengths or n < 2.
double spearman(std::span<const double> x, std::span<const double> y);

// Area under the ROC curve of `scores` for `positive` labels: the probability that a random
// positive outscores a random negative, ties counting one half (Mann-Whitney U / (P N)).
// Throws lagea::Error for different lengths or when either class is empty.
double roc_auc(std::span<const double> scores, const std::vector<bool>& positive);

}  // namespace lagea::encoders

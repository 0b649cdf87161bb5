#include "experiments/reward_probe_report.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace lagea::experiments {
namespace {

std::string cell(double x) { return std::isnan(x) ? "–" : fmt::format("{:.2f}", x); }

const char* kHeader =
    "| variant | signal | return ~ quality | discounted return ~ quality | return ~ progress | "
    "AUC success | gap | step ~ progress | step ~ Δprogress |\n"
    "|---|---|---|---|---|---|---|---|---|\n";

constexpr int kScores = 7;
std::array<double, kScores> scores(const SignalScore& s) {
  return {s.spearman_quality,
          s.spearman_quality_discounted,
          s.spearman_progress,
          s.auc,
          s.gap,
          s.step_progress,
          s.step_delta};
}

std::string row(const std::string& variant, const std::string& signal,
                const std::array<double, kScores>& v) {
  std::vector<std::string> cells;
  for (double x : v) cells.push_back(cell(x));
  return fmt::format("| {} | {} | {} |\n", variant, signal, fmt::join(cells, " | "));
}

// NaN-skipping running means of a SignalScore's scores.
struct ScoreMeans {
  std::array<double, kScores> sum{};
  std::array<int, kScores> count{};
  void add(const SignalScore& s) {
    auto values = scores(s);
    for (int k = 0; k < kScores; ++k) {
      if (std::isnan(values[k])) continue;
      sum[k] += values[k];
      ++count[k];
    }
  }
  std::array<double, kScores> mean() const {
    std::array<double, kScores> m;
    for (int k = 0; k < kScores; ++k) m[k] = count[k] ? sum[k] / count[k] : NAN;
    return m;
  }
};

}  // namespace

std::string probe_markdown(const RewardProbeResult& r) {
  std::string out = fmt::format("### {} ({})\n\n{}\n\n", r.task, r.env_variant, r.recorded);
  out += kHeader;
  for (const auto& v : r.rows) {
    for (const auto& s : v.signals) out += row(v.variant, s.signal, scores(s));
  }
  out += "\nStatistics on one batch of all held-out rows (metrics.csv's columns):\n\n";
  for (const auto& v : r.rows) {
    if (v.stats.empty()) continue;
    std::vector<std::string> items;
    for (const auto& [name, value] : v.stats)
      items.push_back(fmt::format("{} {:.3g}", name, value));
    out += fmt::format("- {}: {}\n", v.variant, fmt::join(items, ", "));
  }
  return out + "\n";
}

std::string probe_summary_markdown(const std::vector<RewardProbeResult>& results) {
  std::vector<std::pair<std::string, std::string>> order;  // (variant, signal), first seen
  std::map<std::pair<std::string, std::string>, ScoreMeans> means;
  for (const auto& r : results) {
    for (const auto& v : r.rows) {
      for (const auto& s : v.signals) {
        auto key = std::make_pair(v.variant, s.signal);
        if (!means.count(key)) order.push_back(key);
        means[key].add(s);
      }
    }
  }
  std::vector<std::string> tasks;
  for (const auto& r : results) tasks.push_back(r.task);
  std::string out =
      fmt::format("### Mean over {} task(s): {}\n\n", results.size(), fmt::join(tasks, ", "));
  out += kHeader;
  for (const auto& key : order) out += row(key.first, key.second, means[key].mean());
  return out + "\n";
}

nlohmann::json to_json(const RewardProbeResult& r) {
  auto number = [](double x) { return std::isnan(x) ? nlohmann::json() : nlohmann::json(x); };
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& v : r.rows) {
    nlohmann::json signals = nlohmann::json::array();
    for (const auto& s : v.signals) {
      signals.push_back({{"signal", s.signal},
                         {"episodes", s.episodes},
                         {"spearman_quality", number(s.spearman_quality)},
                         {"spearman_quality_discounted", number(s.spearman_quality_discounted)},
                         {"spearman_progress", number(s.spearman_progress)},
                         {"auc", number(s.auc)},
                         {"gap", number(s.gap)},
                         {"step_spearman_progress", number(s.step_progress)},
                         {"step_spearman_delta", number(s.step_delta)}});
    }
    nlohmann::json stats = nlohmann::json::object();
    for (const auto& [name, value] : v.stats) stats[name] = value;
    rows.push_back({{"variant", v.variant},
                    {"what", v.what},
                    {"train_s", v.train_s},
                    {"signals", signals},
                    {"stats", stats}});
  }
  return {{"task", r.task},
          {"variant", r.env_variant},
          {"train_seeds", r.train_seeds},
          {"heldout_seeds", r.heldout_seeds},
          {"heldout_successes", r.heldout_successes},
          {"recorded", r.recorded},
          {"record_s", r.record_s},
          {"rows", rows}};
}

}  // namespace lagea::experiments

// Comparing two runs' CSV logs for resume tests.
#pragma once

#include <cmath>
#include <filesystem>
#include <vector>

#include "experiments/run_dir.h"

namespace lagea::experiments {

// Every column except the wall-clock ones (sps, wall_s, the time_* stage breakdown), row by row;
// NaN (no update yet) made comparable.
inline std::vector<std::vector<double>> deterministic_columns(const std::filesystem::path& csv) {
  CsvTable t = read_csv(csv);
  std::vector<std::vector<double>> out;
  for (const auto& row : t.rows) {
    std::vector<double> kept;
    for (size_t i = 0; i < row.size(); ++i) {
      const std::string& name = t.header[i];
      if (name != "sps" && name != "wall_s" && !name.starts_with("time_")) {
        kept.push_back(std::isnan(row[i]) ? -1e300 : row[i]);
      }
    }
    out.push_back(kept);
  }
  return out;
}

}  // namespace lagea::experiments

#include "experiments/where_ran.h"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/build_info.h"
#include "core/error.h"
#include "core/host.h"

namespace lagea::experiments {

namespace {

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "?";
  return name;
}

}  // namespace

std::string where_ran_line(int64_t from_step) {
  nlohmann::json j = {
      {"utc", fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::time(nullptr)))},
      {"host", host_name()},
      {"cpu", cpu_description()},
      {"commit", build_commit()},
      {"from_step", from_step}};
  for (const char* name :
       {"SLURM_JOB_ID", "SLURM_ARRAY_JOB_ID", "SLURM_ARRAY_TASK_ID", "SLURM_RESTART_COUNT"}) {
    if (const char* value = std::getenv(name)) j[name] = value;
  }
  return j.dump();
}

void record_where_ran(const RunDir& dir, int64_t from_step) {
  std::ofstream out(dir.where(), std::ios::app);
  out << where_ran_line(from_step) << "\n";
  if (!out.flush()) fail("cannot write '{}'", dir.where().string());
}

}  // namespace lagea::experiments

// Plans, directories and run outcomes for the sweep tests (local and Slurm launchers).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "experiments/run_dir.h"
#include "experiments/sweep.h"

namespace lagea::experiments {

// An empty directory `name`, one per test: ctest runs a binary's tests as parallel processes,
// and tests sharing a fixture (the report's runs) would otherwise clear each other's files.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (test ? name + "_" + test->test_suite_name() + "." + test->name() : name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// 2 tasks x 2 methods x 2 seeds of 100 steps; the program fails if anything runs it.
inline SweepPlan plan_in(const std::filesystem::path& out) {
  SweepPlan p;
  p.methods = {"sac", "lagea"};
  p.tasks = {"reach", "door-open"};
  p.seeds = {1, 2};
  p.steps = 100;
  p.out = out;
  p.program = "/bin/false";
  return p;
}

inline void write_summary(const std::filesystem::path& dir, double success,
                          bool interrupted = false) {
  std::filesystem::create_directories(dir);
  std::ofstream(RunDir{dir}.summary())
      << "{\"eval_success\": " << success << ", \"interrupted\": " << std::boolalpha << interrupted
      << ", \"wall_s\": 1800, \"steps\": 100}";
}

// The message of the lagea::Error that `f` throws, "" if it throws none.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// An executable shell script at `path` (a stand-in for lagea, sbatch, scontrol ...).
inline std::filesystem::path write_script(const std::filesystem::path& path,
                                          const std::string& body) {
  std::ofstream(path) << "#!/bin/sh\n" << body;
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  return path;
}

}  // namespace lagea::experiments

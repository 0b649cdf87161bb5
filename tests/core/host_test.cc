#include "core/host.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace lagea {
namespace {

// /proc/cpuinfo's first processor's value for a key ("" when it has none), read independently.
std::string cpuinfo(const std::string& key) {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line) && !line.empty();) {
    std::string field = line.substr(0, line.find(':'));
    field.erase(field.find_last_not_of(" \t") + 1);
    if (field == key) return line.substr(line.find(':') + 2);
  }
  return "";
}

TEST(Host, CpuDescriptionNamesTheModelFamilyAndCores) {
  std::string cpu = cpu_description();
  EXPECT_NE(cpu.find(" cores"), std::string::npos) << cpu;
  std::string name = cpuinfo("model name"), family = cpuinfo("cpu family");
  if (!name.empty()) EXPECT_TRUE(cpu.starts_with(name)) << cpu;
  // hosts that share a model name ("AMD EPYC") differ in family and model
  if (!family.empty()) {
    EXPECT_NE(cpu.find("(family " + family + ", model " + cpuinfo("model") + ")"),
              std::string::npos)
        << cpu;
  }
}

TEST(Host, CpuInfoWithEmptyValuesStillDescribesTheCpu) {
  auto path = std::filesystem::path(::testing::TempDir()) / "cpuinfo";
  std::ofstream(path) << "processor\t: 0\nmodel name\t:\ncpu family\t: 25\nmodel\t\t: 17\n\n"
                      << "processor\t: 1\nmodel name\t: Other CPU\n";
  std::string cpu = cpu_description(path);
  EXPECT_TRUE(cpu.starts_with("unknown CPU (family 25, model 17), "))
      << cpu;  // the first processor's only
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lagea

// Facts about the host a number was measured on.
#pragma once

#include <filesystem>
#include <string>

namespace lagea {

// The CPU this process runs on: /proc/cpuinfo's model name, family and model, and the cores its
// affinity allows (a Slurm allocation's, under Slurm), e.g. "AMD EPYC (family 26, model 2), 2
// cores". Cloud hosts share model names ("AMD EPYC"), not speeds: numbers of different hosts do
// not compare. `cpuinfo` is read in place of /proc/cpuinfo (tests).
std::string cpu_description(const std::filesystem::path& cpuinfo = "/proc/cpuinfo");

}  // namespace lagea

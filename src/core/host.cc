#include "core/host.h"

#include <fmt/format.h>
#include <sched.h>

#include <algorithm>
#include <fstream>

namespace lagea {

std::string cpu_description(const std::filesystem::path& cpuinfo) {
  std::ifstream in(cpuinfo);
  std::string model = "unknown CPU", family, model_number;
  // "key\t: value"; a key with no value ("model name\t:") gives ""
  auto value = [](const std::string& line) {
    return line.substr(std::min(line.size(), line.find(':') + 2));
  };
  for (std::string line; std::getline(in, line) && !line.empty();) {  // the first processor's
    if (line.starts_with("model name") && !value(line).empty()) model = value(line);
    if (line.starts_with("cpu family")) family = value(line);
    if (line.starts_with("model\t")) model_number = value(line);
  }
  if (!family.empty()) model += fmt::format(" (family {}, model {})", family, model_number);
  cpu_set_t allowed;
  int cores = sched_getaffinity(0, sizeof(allowed), &allowed) == 0 ? CPU_COUNT(&allowed) : 0;
  return fmt::format("{}, {} cores", model, cores);
}

}  // namespace lagea

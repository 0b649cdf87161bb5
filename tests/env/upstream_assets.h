// Where the upstream scenes are: ../shared/assets/{metaworld_v2,fetch} beside the checkout, or
// LAGEA_UPSTREAM_ASSETS naming the folder that holds them. Tests skip when they are absent.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tasks/family.h"

namespace lagea::env {

inline std::string upstream_assets(const tasks::Family& family) {
  const char* dir = std::getenv("LAGEA_UPSTREAM_ASSETS");
  const char* sub = family.name == "metaworld" ? "metaworld_v2" : family.name.c_str();
  return (std::filesystem::path(dir ? dir : LAGEA_DEFAULT_UPSTREAM_ASSETS) / sub).string();
}

}  // namespace lagea::env

// Owners of MuJoCo's mjModel and mjData, and scene loading. MuJoCo's errors and warnings surface
// as lagea::Error, never as a crash or a silent continue.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <string_view>

namespace lagea::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;
// Models are immutable once loaded and shared between the threads that simulate them.
using SharedModel = std::shared_ptr<const mjModel>;

// Loads an MJCF file; includes and asset paths resolve relative to the file, as in MuJoCo.
SharedModel load_model_file(const std::string& path);
// Loads MJCF from memory; `base_dir` (optional) is where relative includes and assets live.
SharedModel load_model_xml(std::string_view xml, const std::string& base_dir = "");

DataPtr make_data(const mjModel* model);

// Runs `call` with MuJoCo's fatal-error handler redirected: an mju_error inside becomes a
// lagea::Error thrown after the C call has returned (never an exception through C frames).
void guard_mujoco(const char* what, void (*call)(void*), void* arg);

}  // namespace lagea::sim

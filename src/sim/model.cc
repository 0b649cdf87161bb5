#include "sim/model.h"

#include <csetjmp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>

#include "core/error.h"

namespace lagea::sim {
namespace {

// Per-thread state of the error guard: MuJoCo's handlers are process-wide C function pointers,
// so they consult whichever guard is active on the calling thread.
struct GuardState {
  bool active = false;
  std::jmp_buf jump;
  std::string message;
};
thread_local GuardState guard_state;
thread_local std::string last_warning;

void on_mujoco_error(const char* message) {
  if (guard_state.active) {
    guard_state.message = message;
    std::longjmp(guard_state.jump, 1);
  }
  // Outside a guard there is nowhere safe to unwind to: say what happened and stop.
  std::fprintf(stderr, "lagea: fatal MuJoCo error: %s\n", message);
  std::abort();
}

void on_mujoco_warning(const char* message) { last_warning = message; }

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = on_mujoco_error;
    mju_user_warning = on_mujoco_warning;
  });
}

SharedModel share(mjModel* model) { return SharedModel(model, ModelDeleter{}); }

}  // namespace

void guard_mujoco(const char* what, void (*call)(void*), void* arg) {
  install_handlers();
  GuardState& state = guard_state;
  LAGEA_CHECK(!state.active);  // guards do not nest
  state.active = true;
  if (setjmp(state.jump) == 0) {
    call(arg);
    state.active = false;
    return;
  }
  state.active = false;
  fail("MuJoCo error in {}: {}", what, state.message);
}

SharedModel load_model_file(const std::string& path) {
  install_handlers();
  if (!std::filesystem::is_regular_file(path)) fail("scene file '{}' does not exist", path);
  char error[1024] = "";
  last_warning.clear();
  struct Args {
    const char* path;
    char* error;
    mjModel* model = nullptr;
  } args{path.c_str(), error};
  guard_mujoco(
      "mj_loadXML",
      [](void* p) {
        auto* a = static_cast<Args*>(p);
        a->model = mj_loadXML(a->path, nullptr, a->error, 1024);
      },
      &args);
  if (!args.model) fail("cannot load scene '{}': {}", path, error);
  return share(args.model);
}

SharedModel load_model_xml(std::string_view xml, const std::string& base_dir) {
  install_handlers();
  namespace fs = std::filesystem;
  if (!base_dir.empty() && !fs::is_directory(base_dir)) {
    fail("scene base directory '{}' does not exist", base_dir);
  }
  // The text goes into a MuJoCo virtual file system (nothing is written to disk). Naming it
  // inside base_dir makes MuJoCo resolve relative includes and assets from there.
  std::string name = (fs::path(base_dir.empty() ? "." : base_dir) / "lagea_inline.xml").string();
  // mjVFS is megabytes large: keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  struct FreeVfs {
    mjVFS* vfs;
    ~FreeVfs() { mj_deleteVFS(vfs); }
  } free_vfs{vfs.get()};
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0) {
    fail("cannot place in-memory XML in MuJoCo's virtual file system");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], xml.data(), xml.size());
  struct Args {
    const mjVFS* vfs;
    const char* name;
    char error[1024] = "";
    mjModel* model = nullptr;
  } args{vfs.get(), name.c_str()};
  guard_mujoco(
      "mj_loadXML",
      [](void* p) {
        auto* a = static_cast<Args*>(p);
        a->model = mj_loadXML(a->name, a->vfs, a->error, sizeof(a->error));
      },
      &args);
  if (!args.model) fail("cannot load in-memory XML: {}", args.error);
  return share(args.model);
}

DataPtr make_data(const mjModel* model) {
  struct Args {
    const mjModel* model;
    mjData* data = nullptr;
  } args{model};
  guard_mujoco(
      "mj_makeData",
      [](void* p) {
        auto* a = static_cast<Args*>(p);
        a->data = mj_makeData(a->model);
      },
      &args);
  if (!args.data) fail("MuJoCo could not allocate mjData");
  return DataPtr(args.data);
}

}  // namespace lagea::sim

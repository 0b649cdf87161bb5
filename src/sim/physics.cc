#include "sim/physics.h"

#include <string>

#include "core/error.h"

namespace lagea::sim {
namespace {

const char* kind(mjtObj type) {
  switch (type) {
    case mjOBJ_BODY:
      return "body";
    case mjOBJ_SITE:
      return "site";
    case mjOBJ_JOINT:
      return "joint";
    case mjOBJ_GEOM:
      return "geom";
    case mjOBJ_CAMERA:
      return "camera";
    case mjOBJ_ACTUATOR:
      return "actuator";
    case mjOBJ_EQUALITY:
      return "equality";
    default:
      return "object";
  }
}

// Warnings that mean the state is no longer physical.
constexpr mjtWarning kDivergence[] = {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS};

int divergence_count(const mjData* d) {
  int n = 0;
  for (auto w : kDivergence) n += d->warning[w].number;
  return n;
}

}  // namespace

Physics::Physics(SharedModel model) : model_(std::move(model)), data_(make_data(model_.get())) {
  mj_forward(model_.get(), data_.get());
}

Physics Physics::clone() const {
  Physics copy(model_);
  mj_copyData(copy.data_.get(), model_.get(), data_.get());
  copy.diverged_ = diverged_;
  return copy;
}

bool Physics::step(int n) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (int i = 0; i < n && !diverged_; ++i) {
    // MuJoCo's own reset on divergence clears the counters and counts the warning again
    const int before = divergence_count(d);
    mj_step(m, d);
    diverged_ = divergence_count(d) != before;
  }
  return diverged_;
}

void Physics::forward() { mj_forward(model_.get(), data_.get()); }

void Physics::reset() {
  diverged_ = false;
  mj_resetData(model_.get(), data_.get());
  mj_forward(model_.get(), data_.get());
}

bool Physics::has(mjtObj type, std::string_view name) const {
  return mj_name2id(model_.get(), type, std::string(name).c_str()) >= 0;
}

int Physics::id(mjtObj type, std::string_view name) const {
  int i = mj_name2id(model_.get(), type, std::string(name).c_str());
  if (i < 0) fail("the scene has no {} named '{}'", kind(type), name);
  return i;
}

int Physics::mocap_id(std::string_view body) const {
  int b = body_id(body);
  int m = model_->body_mocapid[b];
  if (m < 0) fail("body '{}' is not a mocap body", body);
  return m;
}

std::array<double, 3> Physics::body_pos(int i) const {
  const double* p = data_->xpos + 3 * i;
  return {p[0], p[1], p[2]};
}

std::array<double, 3> Physics::site_pos(int i) const {
  const double* p = data_->site_xpos + 3 * i;
  return {p[0], p[1], p[2]};
}

std::array<double, 4> Physics::body_quat(int i) const {
  const double* q = data_->xquat + 4 * i;
  return {q[0], q[1], q[2], q[3]};
}

double& Physics::joint_qpos(int joint) { return data_->qpos[model_->jnt_qposadr[joint]]; }

}  // namespace lagea::sim

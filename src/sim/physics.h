// Physics: one mjData over a shared, immutable mjModel; stepping with frame skip, divergence
// detection (an outcome, not an error: a policy can drive any scene unstable), and name look-ups
// that fail loudly.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "sim/model.h"

namespace lagea::sim {

class Physics {
 public:
  explicit Physics(SharedModel model);
  static Physics from_file(const std::string& path) { return Physics(load_model_file(path)); }
  static Physics from_xml(std::string_view xml, const std::string& base_dir = "") {
    return Physics(load_model_xml(xml, base_dir));
  }

  Physics(Physics&&) noexcept = default;
  Physics& operator=(Physics&&) noexcept = default;
  // A second Physics on the same model (for another thread), state copied.
  Physics clone() const;

  const mjModel* model() const { return model_.get(); }
  const SharedModel& shared_model() const { return model_; }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  // Advances up to n mj_step calls, stopping at the first that diverges (MuJoCo raised a
  // bad-qacc/qvel/qpos warning and reset the state itself); steps nothing once diverged. Returns
  // diverged().
  bool step(int n = 1);
  // Whether a step diverged since the last reset(): the state is then meaningless until reset().
  bool diverged() const { return diverged_; }
  void forward();
  void reset();

  // Name -> id; throws lagea::Error naming the missing object and its kind.
  int body_id(std::string_view name) const { return id(mjOBJ_BODY, name); }
  int site_id(std::string_view name) const { return id(mjOBJ_SITE, name); }
  int joint_id(std::string_view name) const { return id(mjOBJ_JOINT, name); }
  int geom_id(std::string_view name) const { return id(mjOBJ_GEOM, name); }
  int camera_id(std::string_view name) const { return id(mjOBJ_CAMERA, name); }
  int actuator_id(std::string_view name) const { return id(mjOBJ_ACTUATOR, name); }
  int equality_id(std::string_view name) const { return id(mjOBJ_EQUALITY, name); }
  // Index into mocap_pos for a mocap body.
  int mocap_id(std::string_view body) const;
  bool has(mjtObj type, std::string_view name) const;
  int id(mjtObj type, std::string_view name) const;

  // Positions by id (world frame, after forward/step).
  std::array<double, 3> body_pos(int id) const;
  std::array<double, 3> site_pos(int id) const;
  std::array<double, 4> body_quat(int id) const;  // (w, x, y, z)
  // qpos address of a joint.
  double& joint_qpos(int joint);

 private:
  SharedModel model_;
  DataPtr data_;
  bool diverged_ = false;
};

}  // namespace lagea::sim

// Physics: one mjData over a shared, immutable mjModel; stepping with frame skip, divergence
// detection, and name look-ups that fail loudly.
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

  // Advances n mj_step calls. Throws lagea::Error if the simulation diverged (MuJoCo raised a
  // bad-qacc/instability warning); the state is then unusable until reset().
  void step(int n = 1);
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
};

}  // namespace lagea::sim
